#include "host/run/checkpoint.hpp"

#include <cstdio>
#include <stdexcept>

#include "host/case/atomic_file.hpp"
#include "host/case/digest.hpp"
#include "host/io/h5_writer.hpp"
#include "host/io/state_file.hpp"
#include "host/version.hpp"

namespace gbdvib {
namespace {

constexpr int kRowFields = 20;

void pack_row(const SeriesRow& r, std::vector<double>& out) {
  const double v[kRowFields] = {r.time, r.strain, r.stress, double(r.broken_bonds), double(r.broken_angles),
                                r.U, r.K, r.W, r.D, r.R, double(r.intra_tensile), double(r.intra_shear),
                                double(r.inter_tensile), double(r.inter_shear), double(int(r.phase)),
                                double(r.broken_cells), double(r.ejected_fragments), r.ejected_mass,
                                r.ejected_kinetic_energy, r.flying_kinetic_energy};
  out.insert(out.end(), v, v + kRowFields);
}

SeriesRow unpack_row(const double* v) {
  SeriesRow r{v[0], v[1], v[2], (long long)v[3], (long long)v[4], v[5], v[6], v[7], v[8], v[9]};
  r.intra_tensile = (long long)v[10];
  r.intra_shear = (long long)v[11];
  r.inter_tensile = (long long)v[12];
  r.inter_shear = (long long)v[13];
  r.phase = Phase(int(v[14]));
  r.broken_cells = (long long)v[15];
  r.ejected_fragments = (long long)v[16];
  r.ejected_mass = v[17];
  r.ejected_kinetic_energy = v[18];
  r.flying_kinetic_energy = v[19];  // 0 in a checkpoint from before the column
  return r;
}

// The loop's scalars, in a fixed order (integers are exact as doubles below 2^53).
std::vector<double> pack_loop(const LoopState& s) {
  return {double(s.step), s.t, s.disp, double(int(s.phase)), s.t_load0, s.peak, s.strain_at_peak,
          double(s.near_release), double(s.release.done), double(s.release.step), s.release.time,
          s.release.stress, s.release.strain, s.release.strain_energy, double(s.post_peak_event), double(s.failed),
          s.failure_time, s.next_snapshot_strain, s.next_frame_time, double(s.bb), double(s.ba),
          s.next_snapshot_time, double(s.approach.done), double(s.approach.step), s.approach.time,
          s.approach.stress, s.approach.strain, double(s.approach.broken_bonds)};
}

void unpack_loop(const std::vector<double>& v, LoopState& s) {
  // A checkpoint of a build before the approach's six values is refused by its case digest first
  // (the resolved [loading] lists the approach's keys), so every checkpoint read here has all 28.
  if (v.size() != 28) throw std::runtime_error("checkpoint: the loop state has the wrong size");
  s.step = (long long)v[0];
  s.t = v[1];
  s.disp = v[2];
  s.phase = Phase(int(v[3]));
  s.t_load0 = v[4];
  s.peak = v[5];
  s.strain_at_peak = v[6];
  s.near_release = v[7] != 0;
  s.release.done = v[8] != 0;
  s.release.step = (long long)v[9];
  s.release.time = v[10];
  s.release.stress = v[11];
  s.release.strain = v[12];
  s.release.strain_energy = v[13];
  s.post_peak_event = v[14] != 0;
  s.failed = v[15] != 0;
  s.failure_time = v[16];
  s.next_snapshot_strain = v[17];
  s.next_frame_time = v[18];
  s.bb = (long long)v[19];
  s.ba = (long long)v[20];
  s.next_snapshot_time = v[21];
  s.approach.done = v[22] != 0;
  s.approach.step = (long long)v[23];
  s.approach.time = v[24];
  s.approach.stress = v[25];
  s.approach.strain = v[26];
  s.approach.broken_bonds = (long long)v[27];
}

// A dataset of the checkpoint; a missing one means the file is not a checkpoint.
constexpr const char* kCheckpoint = "gbdvib checkpoint";
template <class T>
std::vector<T> read_ds(const H5Reader& r, const char* name) {
  return r.required<T>(name, kCheckpoint);
}

// A string attribute of the file; "" when it has none (or one that is not a string).
std::string read_string_attr(const H5Reader& r, const char* name) {
  if (!r.has_attribute(r.file(), name)) return "";
  try {
    return r.string_attribute(r.file(), name);
  } catch (const std::runtime_error&) {
    return "";
  }
}

}  // namespace

std::string restart_digest(const std::string& resolved_toml) {
  std::string kept, line;
  bool skip = false;
  for (std::size_t i = 0; i <= resolved_toml.size(); ++i) {
    if (i < resolved_toml.size() && resolved_toml[i] != '\n') {
      line += resolved_toml[i];
      continue;
    }
    if (!line.empty() && line[0] == '[') skip = line == "[stop]" || line == "[output]";
    if (!skip) kept += line + "\n";
    line.clear();
  }
  return text_digest(kept);
}

void write_checkpoint(const std::string& path, const std::string& case_digest, const EngineCheckpoint& e,
                      const LoopState& s) {
  AtomicFile file(path, "the checkpoint");
  {
    H5Writer w(file.tmp());
    w.string_attribute(w.file(), "format", "gbdvib checkpoint 1");
    w.string_attribute(w.file(), "case_digest", case_digest);
    // Which build wrote it: a restart by another build may not give the same bits.
    w.string_attribute(w.file(), "gbdvib_version", version());
    w.string_attribute(w.file(), "source_commit", source_commit());
    w.dataset("loop", pack_loop(s), 0, "loop state (host/run/checkpoint.cpp: pack_loop)");
    std::vector<double> rows;
    for (const SeriesRow& r : s.series) pack_row(r, rows);
    w.dataset("series", rows, kRowFields, "time-series rows (host/run/checkpoint.cpp)");
    const StateSnapshot& st = e.state;
    write_state_datasets(w, st, /*reference=*/nullptr);  // the mesh is the case's
    w.dataset("damp_diss", e.damp_diss, 0, "J/m");
    w.dataset("work_ext", e.work_ext, 0, "J/m");
    w.dataset("work_load", e.work_load, 0, "J/m");
    w.dataset("released", e.rupture_energy, 0, "J/m");
    w.dataset("friction", e.friction, 0, "J/m");
    w.dataset("held_mask", e.held_mask, 0, "bit 0 x, bit 1 y, bit 2 x a retreating wall (common/held_bits.hpp)");
    w.dataset("engine", std::vector<double>{double(st.step), st.time, e.damping, e.load_scale,
                                            double(e.crack_faces)}, 0, "step, time (s), damping, load scale, crack faces");
    if (!s.release_cell_strain.empty()) {  // SFUT after its release: the baseline of what flies
      w.dataset("release_cell_strain", s.release_cell_strain, 0, "J/m");
      w.dataset("release_cell_rupture", s.release_cell_rupture, 0, "J/m");
      w.dataset("release_cell_friction", s.release_cell_friction, 0, "J/m");
      w.dataset("peak_cell_strain", s.peak_cell_strain, 0, "J/m");
    }
    w.close();
  }
  // On disk before it replaces the previous checkpoint: after a crash, the old one or the new.
  file.commit(/*durable=*/true);
}

void read_checkpoint(const std::string& path, const std::string& case_digest, EngineCheckpoint& e,
                     LoopState& s) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const H5Reader f(path, "checkpoint (not an HDF5 file?)");
  if (read_string_attr(f, "format") != "gbdvib checkpoint 1") throw std::runtime_error(path + ": not a gbdvib checkpoint");
  const std::string d = read_string_attr(f, "case_digest");
  if (d != case_digest)
    throw std::runtime_error(path + ": the checkpoint is of another case (case digest " + d + ", this case " +
                             case_digest + "): restart with the case file and --set options it was written with");
  unpack_loop(read_ds<double>(f, "loop"), s);
  const std::vector<double> rows = read_ds<double>(f, "series");
  s.series.clear();
  for (std::size_t k = 0; k + kRowFields <= rows.size(); k += kRowFields) s.series.push_back(unpack_row(&rows[k]));
  StateSnapshot& st = e.state;
  read_state_datasets(f, st, kCheckpoint);
  e.damp_diss = read_ds<double>(f, "damp_diss");
  e.work_ext = read_ds<double>(f, "work_ext");
  e.work_load = read_ds<double>(f, "work_load");
  e.rupture_energy = read_ds<double>(f, "released");
  e.friction = read_ds<double>(f, "friction");
  e.held_mask = read_ds<std::uint8_t>(f, "held_mask");
  const std::vector<double> eng = read_ds<double>(f, "engine");
  if (eng.size() != 5) throw std::runtime_error(path + ": bad engine record");
  st.step = (long long)eng[0];
  st.time = eng[1];
  e.damping = eng[2];
  e.load_scale = eng[3];
  e.crack_faces = eng[4] != 0;
  // Optional: written after an SFUT's release (absent in checkpoints from before the account)
  s.release_cell_strain.clear();
  s.release_cell_rupture.clear();
  s.release_cell_friction.clear();
  s.peak_cell_strain.clear();
  if (f.exists("release_cell_strain")) {
    s.release_cell_strain = read_ds<double>(f, "release_cell_strain");
    s.release_cell_rupture = read_ds<double>(f, "release_cell_rupture");
    s.release_cell_friction = read_ds<double>(f, "release_cell_friction");
    const std::size_t cells = st.rupture_mask.size();
    // the largest strain energies since the release: absent in checkpoints from before they were kept
    s.peak_cell_strain = f.exists("peak_cell_strain") ? read_ds<double>(f, "peak_cell_strain") : s.release_cell_strain;
    if (s.release_cell_strain.size() != cells || s.release_cell_rupture.size() != cells ||
        s.release_cell_friction.size() != cells || s.peak_cell_strain.size() != cells)
      throw std::runtime_error(path + ": the release's cell accounts do not match its cells");
  }
}

}  // namespace gbdvib
