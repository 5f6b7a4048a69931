// Declared parameters, in the manner of deal.II's ParameterHandler: every key of a case file is
// declared exactly once, bound to the struct member it fills, with its type, default, range and
// doc. The same declaration reads TOML (rejecting unknown keys and out-of-range values with
// file:line), writes the resolved value back, and documents itself (`--list-parameters`).
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <toml.hpp>
#include <vector>

#include "bfsph/error.hpp"

namespace bfsph {

using Point2 = std::array<double, 2>;

// Where a table being read came from; `key_prefix` is "particles." or "fluid[2]." for messages.
struct ReadContext {
  std::string file;
  std::filesystem::path base_dir;
  std::string key_prefix;
  bool check_paths = true;
};

std::string format_real(double value);
std::string quote_toml(const std::string& text);
std::string where(const ReadContext& ctx, const toml::value& value);

template <class S>
class ParameterTable {
 public:
  ParameterTable(std::string name, std::string doc)
      : name_(std::move(name)), doc_(std::move(doc)) {}

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }

  ParameterTable& real(std::string key, double S::*field, std::optional<double> fallback, double lo,
                       double hi, std::string doc) {
    std::string range = "[" + format_real(lo) + ", " + format_real(hi) + "]";
    add(
        key, "real in " + range, fallback ? format_real(*fallback) : "", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) {
            if (!fallback) throw missing(ctx, key, doc);
            s.*field = *fallback;
            return;
          }
          s.*field = read_real(*v, ctx, key, lo, hi, range);
        },
        [=](const S& s) { return format_real(s.*field); });
    return *this;
  }

  // A real with no default: absent means "not set", which the struct's own validation interprets.
  ParameterTable& optional_real(std::string key, std::optional<double> S::*field, double lo,
                                double hi, std::string doc) {
    std::string range = "[" + format_real(lo) + ", " + format_real(hi) + "]";
    add(
        key, "real in " + range + " (optional)", "unset", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          s.*field =
              v ? std::optional<double>(read_real(*v, ctx, key, lo, hi, range)) : std::nullopt;
        },
        [=](const S& s) -> std::string {
          return (s.*field) ? format_real(*(s.*field)) : std::string();
        });
    return *this;
  }

  ParameterTable& integer(std::string key, int S::*field, int fallback, int lo, int hi,
                          std::string doc) {
    std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    add(
        key, "integer in " + range, std::to_string(fallback), doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) {
            s.*field = fallback;
            return;
          }
          if (!v->is_integer()) throw type_error(ctx, *v, key, "an integer");
          auto x = v->as_integer();
          if (x < lo || x > hi)
            throw InputError(where(ctx, *v) + ctx.key_prefix + key + " = " + std::to_string(x) +
                             " is out of range " + range);
          s.*field = static_cast<int>(x);
        },
        [=](const S& s) { return std::to_string(s.*field); });
    return *this;
  }

  ParameterTable& boolean(std::string key, bool S::*field, bool fallback, std::string doc) {
    add(
        key, "boolean", fallback ? "true" : "false", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) {
            s.*field = fallback;
            return;
          }
          if (!v->is_boolean()) throw type_error(ctx, *v, key, "true or false");
          s.*field = v->as_boolean();
        },
        [=](const S& s) -> std::string { return (s.*field) ? "true" : "false"; });
    return *this;
  }

  ParameterTable& text(std::string key, std::string S::*field, std::optional<std::string> fallback,
                       std::string doc) {
    add(
        key, "string", fallback ? quote_toml(*fallback) : "", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) {
            if (!fallback) throw missing(ctx, key, doc);
            s.*field = *fallback;
            return;
          }
          s.*field = read_string(*v, ctx, key);
        },
        [=](const S& s) { return quote_toml(s.*field); });
    return *this;
  }

  // A name that becomes part of file names and CSV column names (a gauge's): letters, digits,
  // '_', '.' and '-' only, so that it can neither leave its folder nor break a CSV header.
  ParameterTable& name_text(std::string key, std::string S::*field, std::string doc) {
    add(
        key, "name ([A-Za-z0-9_.-]+)", "", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) throw missing(ctx, key, doc);
          const auto text = read_string(*v, ctx, key);
          const auto bad = std::find_if(text.begin(), text.end(), [](char c) {
            return !(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ||
                     c == '-');
          });
          if (text.empty() || bad != text.end())
            throw InputError(where(ctx, *v) + ctx.key_prefix + key + " = " + quote_toml(text) +
                             ": a name may hold only letters, digits, '_', '.' and '-'" +
                             (text.empty() ? " and may not be empty" : ""));
          s.*field = text;
        },
        [=](const S& s) { return quote_toml(s.*field); });
    return *this;
  }

  ParameterTable& choice(std::string key, std::string S::*field, std::string fallback,
                         std::vector<std::string> choices, std::string doc) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : " | ") + c;
    add(
        key, "one of " + list, quote_toml(fallback), doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) {
            s.*field = fallback;
            return;
          }
          auto text = read_string(*v, ctx, key);
          for (const auto& c : choices)
            if (c == text) {
              s.*field = text;
              return;
            }
          throw InputError(where(ctx, *v) + ctx.key_prefix + key + " = \"" + text +
                           "\" is not one of " + list);
        },
        [=](const S& s) { return quote_toml(s.*field); });
    return *this;
  }

  // A file path, relative to the case file's folder; written back as an absolute path.
  ParameterTable& path(std::string key, std::filesystem::path S::*field, bool required,
                       std::string doc) {
    add(
        key, "path (relative to the case file)", required ? "" : "\"\"", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          if (!v) {
            if (required) throw missing(ctx, key, doc);
            s.*field = std::filesystem::path();
            return;
          }
          auto text = read_string(*v, ctx, key);
          std::filesystem::path p(text);
          if (p.is_relative()) p = ctx.base_dir / p;
          p = p.lexically_normal();
          if (ctx.check_paths && !std::filesystem::is_regular_file(p))
            throw InputError(where(ctx, *v) + ctx.key_prefix + key + " = \"" + text + "\": " +
                             (std::filesystem::exists(p)
                                  ? "is not a regular file (a folder, FIFO or device)"
                                  : "no such file") +
                             " (" + p.string() + ")");
          s.*field = p;
        },
        [=](const S& s) { return quote_toml((s.*field).string()); });
    return *this;
  }

  // A polygon: an array of [x, y] pairs of reals. Absent means empty.
  ParameterTable& points(std::string key, std::vector<Point2> S::*field, std::string doc) {
    add(
        key, "array of [x, y]", "[]", doc,
        [=](S& s, const toml::value* v, const ReadContext& ctx) {
          (s.*field).clear();
          if (!v) return;
          if (!v->is_array()) throw type_error(ctx, *v, key, "an array of [x, y] pairs");
          for (const auto& item : v->as_array()) {
            if (!item.is_array() || item.as_array().size() != 2)
              throw type_error(ctx, item, key, "an [x, y] pair");
            Point2 p{};
            for (int k = 0; k < 2; ++k) {
              p[k] = read_real(item.as_array()[k], ctx, key, -1e12, 1e12, "finite");
            }
            (s.*field).push_back(p);
          }
        },
        [=](const S& s) {
          std::string out = "[";
          for (const auto& p : s.*field)
            out +=
                (out.size() > 1 ? ", [" : "[") + format_real(p[0]) + ", " + format_real(p[1]) + "]";
          return out + "]";
        });
    return *this;
  }

  // Reads one TOML table (or defaults when `table` is null) into `out`.
  void read(const toml::value* table, S& out, const ReadContext& ctx) const {
    if (table) {
      if (!table->is_table())
        throw InputError(where(ctx, *table) + "[" + name_ + "] must be a table");
      for (const auto& [key, value] : table->as_table()) {
        bool known = false;
        for (const auto& p : params_) known = known || p.key == key;
        if (!known)
          throw InputError(where(ctx, value) + "unknown key " + ctx.key_prefix + key +
                           " (known keys in [" + name_ + "]: " + known_keys() + ")");
      }
    }
    for (const auto& p : params_) {
      const toml::value* v = nullptr;
      if (table && table->as_table().count(p.key)) v = &table->as_table().at(p.key);
      p.read(out, v, ctx);
    }
  }

  void write(const S& in, std::ostream& os) const {
    for (const auto& p : params_) {
      auto value = p.format(in);
      if (value.empty()) continue;  // unset optional
      os << p.key << " = " << value << "  # " << p.doc << "\n";
    }
  }

  void describe(std::ostream& os, const std::string& header) const {
    os << header << "  — " << doc_ << "\n";
    for (const auto& p : params_) {
      os << "  " << p.key << "  (" << p.type << (p.fallback.empty() ? ", required" : "")
         << (p.fallback.empty() ? "" : ", default " + p.fallback) << ")\n      " << p.doc << "\n";
    }
  }

 private:
  struct Param {
    std::string key, type, fallback, doc;
    std::function<void(S&, const toml::value*, const ReadContext&)> read;
    std::function<std::string(const S&)> format;
  };

  void add(std::string key, std::string type, std::string fallback, std::string doc,
           std::function<void(S&, const toml::value*, const ReadContext&)> read,
           std::function<std::string(const S&)> format) {
    params_.push_back({std::move(key), std::move(type), std::move(fallback), std::move(doc),
                       std::move(read), std::move(format)});
  }

  std::string known_keys() const {
    std::string out;
    for (const auto& p : params_) out += (out.empty() ? "" : ", ") + p.key;
    return out;
  }

  static InputError missing(const ReadContext& ctx, const std::string& key,
                            const std::string& doc) {
    return InputError(ctx.file + ": missing required key " + ctx.key_prefix + key + " (" + doc +
                      ")");
  }

  static InputError type_error(const ReadContext& ctx, const toml::value& v, const std::string& key,
                               const std::string& expected) {
    return InputError(where(ctx, v) + ctx.key_prefix + key + " must be " + expected);
  }

  static double read_real(const toml::value& v, const ReadContext& ctx, const std::string& key,
                          double lo, double hi, const std::string& range) {
    double x = 0;
    if (v.is_floating())
      x = v.as_floating();
    else if (v.is_integer())
      x = static_cast<double>(v.as_integer());
    else
      throw type_error(ctx, v, key, "a number");
    if (!std::isfinite(x))
      throw InputError(where(ctx, v) + ctx.key_prefix + key + " must be finite");
    if (x < lo || x > hi)
      throw InputError(where(ctx, v) + ctx.key_prefix + key + " = " + format_real(x) +
                       " is out of range " + range);
    return x;
  }

  // A string without control characters (U+0000-U+001F and U+007F) other than tab and newline:
  // they reached case.h5 raw, and the solver could not parse its own case back.
  static std::string read_string(const toml::value& v, const ReadContext& ctx,
                                 const std::string& key) {
    if (!v.is_string()) throw type_error(ctx, v, key, "a string");
    const auto& text = v.as_string().str;
    for (std::size_t k = 0; k < text.size(); ++k) {
      const auto c = static_cast<unsigned char>(text[k]);
      if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7f) {
        char code[8];
        std::snprintf(code, sizeof code, "U+%04X", c);
        throw InputError(where(ctx, v) + ctx.key_prefix + key + " holds the control character " +
                         code + " at character " + std::to_string(k + 1) +
                         " (not allowed in a case string)");
      }
    }
    return text;
  }

  std::string name_, doc_;
  std::vector<Param> params_;
};

}  // namespace bfsph
