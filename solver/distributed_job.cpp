#include "solver/distributed_job.h"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/byte_stream.h"

namespace tmdfe::solver {

namespace {

constexpr std::uint64_t kJobMagic = 0x31424f4a44464d54ULL;     // "TMFDJOB1"
constexpr std::uint64_t kResultMagic = 0x31534552444d4654ULL;  // "TFMDRES1"

void phase(ByteWriter& w, const PhaseTime& t) {
  w.pod(t.wall);
  w.pod(t.cpu);
}

PhaseTime phase(ByteReader& r) {
  PhaseTime t;
  t.wall = r.pod<double>();
  t.cpu = r.pod<double>();
  return t;
}

void put(ByteWriter& w, const ModalOptions& o) {
  w.pod(o.n_modes);
  w.pod(o.band_hz_min);
  w.pod(o.band_hz_max);
  w.pod(o.shift);
  w.pod(o.tolerance);
  w.pod(o.dense_limit);
  w.pod(o.max_iterations);
}

ModalOptions get_options(ByteReader& r) {
  ModalOptions o;
  o.n_modes = r.pod<int>();
  o.band_hz_min = r.pod<double>();
  o.band_hz_max = r.pod<double>();
  o.shift = r.pod<double>();
  o.tolerance = r.pod<double>();
  o.dense_limit = r.pod<int>();
  o.max_iterations = r.pod<int>();
  return o;
}

void put(ByteWriter& w, const ModalResult& m) {
  w.pod(static_cast<int>(m.status));
  w.text(m.message);
  w.text(m.method);
  w.pod(m.failed_dof);
  w.matrix(m.eigenvalues);
  w.matrix(m.modes);
  w.matrix(m.frequencies_hz);
  w.matrix(m.relative_residuals);
  w.pod(m.sturm_count);
  w.pod(m.sturm_expected);
  w.pod(m.sturm_shift);
  w.pod(m.shift_used);
  w.pod(m.n_iterations);
  w.pod(m.n_factorizations);
  const ModalTimings& t = m.timings;
  for (const PhaseTime* p : {&t.factorize, &t.lanczos, &t.solve, &t.purify, &t.sturm,
                             &t.residuals}) {
    phase(w, *p);
  }
  w.pod(t.n_solves);
}

ModalResult get_modal(ByteReader& r) {
  ModalResult m;
  m.status = static_cast<ModalStatus>(r.pod<int>());
  m.message = r.text();
  m.method = r.text();
  m.failed_dof = r.pod<Index>();
  m.eigenvalues = r.vector();
  m.modes = r.matrix();
  m.frequencies_hz = r.vector();
  m.relative_residuals = r.vector();
  m.sturm_count = r.pod<Index>();
  m.sturm_expected = r.pod<Index>();
  m.sturm_shift = r.pod<double>();
  m.shift_used = r.pod<double>();
  m.n_iterations = r.pod<int>();
  m.n_factorizations = r.pod<int>();
  ModalTimings& t = m.timings;
  for (PhaseTime* p : {&t.factorize, &t.lanczos, &t.solve, &t.purify, &t.sturm,
                       &t.residuals}) {
    *p = phase(r);
  }
  t.n_solves = r.pod<Index>();
  return m;
}

}  // namespace

void write_exchange_file(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::path tmp = path;
  tmp += ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

std::string read_exchange_file(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string encode_job(const DistributedJob& job) {
  ByteWriter w;
  w.pod(kJobMagic);
  w.pod(static_cast<int>(job.kind));
  w.pod(job.n_reduced);
  put(w, job.modal);
  w.matrix(job.rhs);
  w.pod(static_cast<int>(job.static_method));
  w.pod(job.cg_tolerance);
  return w.take();
}

DistributedJob decode_job(std::string_view bytes) {
  ByteReader r(bytes, "distributed job file");
  if (r.pod<std::uint64_t>() != kJobMagic) throw std::runtime_error("not a tmdfe job file");
  DistributedJob job;
  job.kind = static_cast<JobKind>(r.pod<int>());
  job.n_reduced = r.pod<Index>();
  job.modal = get_options(r);
  job.rhs = r.matrix();
  job.static_method = static_cast<StaticMethod>(r.pod<int>());
  job.cg_tolerance = r.pod<double>();
  r.end();
  return job;
}

std::string encode_result(const DistributedResult& res) {
  ByteWriter w;
  w.pod(kResultMagic);
  w.pod(res.status);
  w.pod(static_cast<int>(res.kind));
  w.text(res.message);
  w.text(res.backend);
  put(w, res.modal);
  w.matrix(res.solution);
  w.pod(res.iterations);
  w.pod<std::uint64_t>(res.ranks.size());
  for (const RankFigures& f : res.ranks) w.pod(f);
  for (const PhaseTime* p : {&res.read, &res.partition, &res.assembly, &res.solve}) phase(w, *p);
  w.pod(res.edge_cut);
  return w.take();
}

DistributedResult decode_result(std::string_view bytes) {
  ByteReader r(bytes, "distributed result file");
  if (r.pod<std::uint64_t>() != kResultMagic) throw std::runtime_error("not a tmdfe result file");
  DistributedResult res;
  res.status = r.pod<int>();
  res.kind = static_cast<JobKind>(r.pod<int>());
  res.message = r.text();
  res.backend = r.text();
  res.modal = get_modal(r);
  res.solution = r.matrix();
  res.iterations = r.pod<int>();
  const auto n = r.pod<std::uint64_t>();
  if (n > 1u << 20) throw std::runtime_error("distributed result file: bad rank count");
  res.ranks.resize(n);
  for (RankFigures& f : res.ranks) f = r.pod<RankFigures>();
  for (PhaseTime* p : {&res.read, &res.partition, &res.assembly, &res.solve}) *p = phase(r);
  res.edge_cut = r.pod<Index>();
  r.end();
  return res;
}

}  // namespace tmdfe::solver
