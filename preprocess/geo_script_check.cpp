#include <cctype>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bed_profile.hpp"
#include "bfsph/error.hpp"

namespace bfsph {

namespace {

// The statements of gmsh's .geo language that act outside the model: run a program, write or
// create files, stop or pause the process. A bed model needs none of them, and a model handed
// on by someone else must not run anything when a case is preprocessed.
const std::set<std::string> outside_the_model = {"SystemCall", "NonBlockingSystemCall",
                                                 "OnelabRun",  "Exit",
                                                 "Abort",      "Sleep",
                                                 "CreateDir",  "Save",
                                                 "Print"};

constexpr int max_include_depth = 16;
// Marks where a string ended in code_only's text: the strings are counted by it.
constexpr char string_end = '\x01';

std::string slurp(const std::filesystem::path& file, const std::string& where) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where + "cannot read " + file.string());
  return {std::istreambuf_iterator<char>(in), {}};
}

// The text with comments and string contents blanked (newlines kept, for line numbers).
std::string code_only(const std::string& text, std::vector<std::string>& strings) {
  std::string out = text;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (out.compare(k, 2, "//") == 0) {
      while (k < out.size() && out[k] != '\n') out[k++] = ' ';
    } else if (out.compare(k, 2, "/*") == 0) {
      for (; k < out.size() && out.compare(k, 2, "*/") != 0; ++k)
        if (out[k] != '\n') out[k] = ' ';
      if (k < out.size()) out[k] = out[k + 1] = ' ';
    } else if (out[k] == '"') {
      std::string s;
      for (++k; k < out.size() && out[k] != '"'; ++k) {
        s += out[k];
        if (out[k] != '\n') out[k] = ' ';
      }
      strings.push_back(s);
      if (k < out.size()) out[k] = string_end;
    }
  }
  return out;
}

void check_script(const std::filesystem::path& file, std::vector<std::filesystem::path>& stack) {
  const std::string text = slurp(file, stack.empty() ? "" : stack.back().string() + ": ");
  std::vector<std::string> strings;
  const std::string code = code_only(text, strings);
  stack.push_back(std::filesystem::weakly_canonical(file));
  std::size_t line = 1, string_index = 0;
  for (std::size_t k = 0; k < code.size();) {
    const char c = code[k];
    if (c == '\n') ++line;
    if (c == string_end) ++string_index;
    if (!(std::isalpha(static_cast<unsigned char>(c)) || c == '_') ||
        (k > 0 && (std::isalnum(static_cast<unsigned char>(code[k - 1])) || code[k - 1] == '_'))) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < code.size() &&
           (std::isalnum(static_cast<unsigned char>(code[end])) || code[end] == '_'))
      ++end;
    const std::string word = code.substr(k, end - k);
    const std::string at = file.string() + ":" + std::to_string(line) + ": ";
    if (outside_the_model.count(word))
      throw InputError(at + word +
                       " acts outside the model (runs a program, writes a file or stops the "
                       "process); bfsph reads a bed model only: remove it");
    // Printf "..." > "file" appends to a file; Printf alone only prints.
    if (word == "Printf") {
      const auto statement_end = code.find(';', end);
      if (code.substr(end, statement_end - end).find('>') != std::string::npos)
        throw InputError(at + "Printf > writes a file; bfsph reads a bed model only: remove it");
    }
    if (word == "Include") {
      std::size_t q = end;
      while (q < code.size() && std::isspace(static_cast<unsigned char>(code[q]))) ++q;
      // A literal name is the string that opens here (its quote is kept in `code`). A computed
      // one (Include StrCat(...)) is gmsh's to resolve; a cycle through it is not seen here.
      if (q >= code.size() || code[q] != '"') {
        k = end;
        continue;
      }
      const std::size_t index = string_index;
      auto included = std::filesystem::path(strings[index]);
      if (included.is_relative()) included = file.parent_path() / included;
      std::error_code ec;
      if (!std::filesystem::is_regular_file(included, ec))
        throw InputError(at + "Include \"" + strings[index] + "\": no such file");
      // gmsh follows a cycle until it runs out of file handles, then says "Unable to open file".
      const auto canonical = std::filesystem::weakly_canonical(included);
      for (const auto& open : stack)
        if (open == canonical) {
          std::string chain;
          for (const auto& f : stack) chain += f.filename().string() + " -> ";
          throw InputError(at + "Include \"" + strings[index] + "\" makes a cycle (" + chain +
                           canonical.filename().string() + ")");
        }
      if (static_cast<int>(stack.size()) >= max_include_depth)
        throw InputError(at + "Include nests more than " + std::to_string(max_include_depth) +
                         " files deep");
      check_script(included, stack);
    }
    k = end;
  }
  stack.pop_back();
}

}  // namespace

void check_geo_script(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> stack;
  check_script(file, stack);
}

}  // namespace bfsph
