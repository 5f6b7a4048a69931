#include "bfsph/particles_h5.hpp"

#include <cmath>
#include <string>

#include "bfsph/error.hpp"

namespace bfsph {

void write_particles(H5File& file, const std::string& group, const Particles& pa) {
  file.write(group + "/id", pa.id);
  file.write(group + "/kind", pa.kind);
  file.write(group + "/xi", pa.xi);
  file.write(group + "/zeta", pa.zeta);
  file.write(group + "/u", pa.u);
  file.write(group + "/v", pa.v);
  file.write(group + "/p", pa.p);
  file.write(group + "/volume", pa.volume);
}

Particles read_particles(const H5File& file, const std::string& group) {
  Particles pa;
  pa.id = file.read_int64(group + "/id");
  pa.kind = file.read_int32(group + "/kind");
  pa.xi = file.read_doubles(group + "/xi");
  pa.zeta = file.read_doubles(group + "/zeta");
  pa.u = file.read_doubles(group + "/u");
  pa.v = file.read_doubles(group + "/v");
  pa.p = file.read_doubles(group + "/p");
  pa.volume = file.read_doubles(group + "/volume");
  const auto n = pa.xi.size();
  for (auto size : {pa.id.size(), pa.kind.size(), pa.zeta.size(), pa.u.size(), pa.v.size(),
                    pa.p.size(), pa.volume.size()})
    if (size != n)
      throw InputError(file.path().string() + ": the " + group +
                       " datasets have different lengths");
  // Named here, with the file: a NaN position stopped the solver inside the neighbour search
  // ("non-finite particle position", no file), and kind 7 was accepted as a particle.
  for (std::size_t i = 0; i < n; ++i) {
    const auto where = [&](const char* name) {
      return file.path().string() + ": " + group + "/" + name + "[" + std::to_string(i) +
             "] (particle id " + std::to_string(pa.id[i]) + ")";
    };
    if (pa.kind[i] < 0 || pa.kind[i] > 2)
      throw InputError(where("kind") + " is " + std::to_string(pa.kind[i]) +
                       " (expected 0 fluid, 1 wall, 2 dummy)");
    if (!std::isfinite(pa.xi[i])) throw InputError(where("xi") + " is not finite");
    if (!std::isfinite(pa.zeta[i])) throw InputError(where("zeta") + " is not finite");
    if (!(std::isfinite(pa.volume[i]) && pa.volume[i] > 0))
      throw InputError(where("volume") + " is " + std::to_string(pa.volume[i]) +
                       " (expected a positive number)");
  }
  return pa;
}

}  // namespace bfsph
