#include "bfsph/case_file.hpp"

#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>

#include "bfsph/atomic_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
#include "bfsph/particles_h5.hpp"

namespace bfsph {

void write_case_file(const std::filesystem::path& path, const CaseData& data) {
  write_atomically(path,
                   [&](const std::filesystem::path& tmp) { write_case_file_direct(tmp, data); });
}

void write_case_file_direct(const std::filesystem::path& path, const CaseData& data) {
  {
    auto file = H5File::create(path);
    file.checksum_datasets();
    file.set_attribute("/", "format", std::string(case_file_format));
    file.set_attribute("/", "version", case_file_version);
    file.set_attribute("/", "dx", data.dx);
    const auto& pa = data.particles;
    file.set_attribute("/", "n_fluid", static_cast<std::int64_t>(pa.count(ParticleKind::fluid)));
    file.set_attribute("/", "n_wall", static_cast<std::int64_t>(pa.count(ParticleKind::wall)));
    file.set_attribute("/", "n_dummy", static_cast<std::int64_t>(pa.count(ParticleKind::dummy)));
    file.write_text("/case", data.resolved_toml);
    const auto& s = data.samples;
    file.write("/bottom/x", s.x);
    file.write("/bottom/h_input", s.h_input);
    file.write("/bottom/h", s.h);
    file.write("/bottom/dh", s.dh);
    file.write("/bottom/d2h", s.d2h);
    file.write("/bottom/spline/knots", data.bottom.knots());
    file.write("/bottom/spline/values", data.bottom.values());
    file.write("/bottom/spline/moments", data.bottom.moments());
    std::vector<double> x(pa.size()), y(pa.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      x[i] = pa.xi[i];
      y[i] = pa.zeta[i] + data.bottom.value(pa.xi[i]);
    }
    write_particles(file, "/particles", pa);
    file.write("/particles/x", x);
    file.write("/particles/y", y);
    file.close();
  }
}

CaseData read_case_file(const std::filesystem::path& path) {
  auto file = H5File::open_read(path);
  require_format(file, case_file_format, case_file_version);
  CaseData d;
  d.resolved_toml = file.read_text("/case");
  d.dx = file.attribute_double("/", "dx");
  try {
    d.bottom = CubicSpline::from_moments(file.read_doubles("/bottom/spline/knots"),
                                         file.read_doubles("/bottom/spline/values"),
                                         file.read_doubles("/bottom/spline/moments"));
  } catch (const std::invalid_argument& e) {
    throw InputError(path.string() + ": /bottom/spline is inconsistent: " + e.what());
  }
  auto& s = d.samples;
  s.x = file.read_doubles("/bottom/x");
  s.h_input = file.read_doubles("/bottom/h_input");
  s.h = file.read_doubles("/bottom/h");
  s.dh = file.read_doubles("/bottom/dh");
  s.d2h = file.read_doubles("/bottom/d2h");
  d.particles = read_particles(file, "/particles");
  return d;
}

namespace {

// 64-bit FNV-1a: not a defence against forgery, an identity for files of the same folder.
class Fnv {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
      hash_ ^= b[k];
      hash_ *= 0x100000001b3ULL;
    }
  }
  template <class T>
  void array(const std::vector<T>& v) {
    const std::uint64_t n = v.size();  // the length first, so that arrays cannot run together
    bytes(&n, sizeof n);
    bytes(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& t) {
    const std::uint64_t n = t.size();
    bytes(&n, sizeof n);
    bytes(t.data(), t.size());
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash_));
    return buf;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// The resolved case text as far as the solver's results depend on it: without comments (the
// source's path), [time], and the tables only the postprocess reads.
std::string physics_text(const std::string& resolved) {
  static const std::set<std::string> ignored = {"[time]",    "[case]",        "[[gauge]]",
                                                "[[probe]]", "[[reference]]", "[[plot]]"};
  std::istringstream in(resolved);
  std::string out;
  bool skipping = false;
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line[first] == '[') {
      auto header = line.substr(first);
      header = header.substr(0, header.find_last_of(']') + 1);
      skipping = ignored.count(header) > 0;
    }
    if (!skipping) out += line + '\n';
  }
  return out;
}

}  // namespace

bool is_preprocess_output(std::string_view name) {
  return name == "case.h5" || name == "case.resolved.toml" || name == "bottom.csv" ||
         name == "initial.vtu";
}

std::string run_identity(const CaseData& data) {
  Fnv h;
  h.text(physics_text(data.resolved_toml));
  h.bytes(&data.dx, sizeof data.dx);
  h.array(data.bottom.knots());
  h.array(data.bottom.values());
  h.array(data.bottom.moments());
  const auto& pa = data.particles;
  h.array(pa.id);
  h.array(pa.kind);
  for (const auto* v : {&pa.xi, &pa.zeta, &pa.u, &pa.v, &pa.p, &pa.volume}) h.array(*v);
  return h.hex();
}

}  // namespace bfsph
