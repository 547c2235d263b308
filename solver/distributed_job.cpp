#include "solver/distributed_job.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace tmdfe::solver {

namespace {

constexpr std::uint64_t kJobMagic = 0x31424f4a44464d54ULL;     // "TMFDJOB1"
constexpr std::uint64_t kResultMagic = 0x31534552444d4654ULL;  // "TFMDRES1"

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out.append(s);
  }
  void matrix(const Matrix& m) {
    pod<std::int64_t>(m.rows());
    pod<std::int64_t>(m.cols());
    out.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * m.size());
  }
  void vector(const Vector& v) { matrix(v); }
  void phase(const PhaseTime& t) {
    pod(t.wall);
    pod(t.cpu);
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  template <class T>
  T pod() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    if (n > left()) throw std::runtime_error("distributed job file truncated");
    std::string s(b_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  Matrix matrix() {
    const auto r = pod<std::int64_t>(), c = pod<std::int64_t>();
    if (r < 0 || c < 0 || (r > 0 && static_cast<std::uint64_t>(c) > left() / 8 / r)) {
      throw std::runtime_error("distributed job file truncated");
    }
    Matrix m(r, c);
    take(m.data(), sizeof(double) * m.size());
    return m;
  }
  Vector vector() {
    const Matrix m = matrix();
    if (m.cols() > 1) throw std::runtime_error("distributed job file: a matrix for a vector");
    return m.cols() == 1 ? Vector(m.col(0)) : Vector();
  }
  PhaseTime phase() {
    PhaseTime t;
    t.wall = pod<double>();
    t.cpu = pod<double>();
    return t;
  }
  void end() const {
    if (pos_ != b_.size()) throw std::runtime_error("distributed job file has trailing data");
  }

 private:
  std::size_t left() const { return b_.size() - pos_; }
  void take(void* p, std::size_t n) {
    if (n > left()) throw std::runtime_error("distributed job file truncated");
    std::memcpy(p, b_.data() + pos_, n);
    pos_ += n;
  }
  std::string_view b_;
  std::size_t pos_ = 0;
};

void put(Writer& w, const ModalOptions& o) {
  w.pod(o.n_modes);
  w.pod(o.band_hz_min);
  w.pod(o.band_hz_max);
  w.pod(o.shift);
  w.pod(o.tolerance);
  w.pod(o.dense_limit);
  w.pod(o.max_iterations);
}

ModalOptions get_options(Reader& r) {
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

void put(Writer& w, const ModalResult& m) {
  w.pod(static_cast<int>(m.status));
  w.text(m.message);
  w.text(m.method);
  w.pod(m.failed_dof);
  w.vector(m.eigenvalues);
  w.matrix(m.modes);
  w.vector(m.frequencies_hz);
  w.vector(m.relative_residuals);
  w.pod(m.sturm_count);
  w.pod(m.sturm_expected);
  w.pod(m.sturm_shift);
  w.pod(m.shift_used);
  w.pod(m.n_iterations);
  w.pod(m.n_factorizations);
  const ModalTimings& t = m.timings;
  for (const PhaseTime* p : {&t.factorize, &t.lanczos, &t.solve, &t.purify, &t.sturm,
                             &t.residuals}) {
    w.phase(*p);
  }
  w.pod(t.n_solves);
}

ModalResult get_modal(Reader& r) {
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
    *p = r.phase();
  }
  t.n_solves = r.pod<Index>();
  return m;
}

}  // namespace

std::string encode_job(const DistributedJob& job) {
  Writer w;
  w.pod(kJobMagic);
  w.pod(static_cast<int>(job.kind));
  w.pod(job.n_reduced);
  put(w, job.modal);
  w.matrix(job.rhs);
  w.pod(static_cast<int>(job.static_method));
  w.pod(job.cg_tolerance);
  return std::move(w.out);
}

DistributedJob decode_job(std::string_view bytes) {
  Reader r(bytes);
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
  Writer w;
  w.pod(kResultMagic);
  w.pod(res.status);
  w.text(res.message);
  w.text(res.backend);
  put(w, res.modal);
  w.matrix(res.solution);
  w.pod(res.iterations);
  w.pod<std::uint64_t>(res.ranks.size());
  for (const RankFigures& f : res.ranks) w.pod(f);
  for (const PhaseTime* p : {&res.read, &res.partition, &res.assembly, &res.solve}) w.phase(*p);
  w.pod(res.edge_cut);
  return std::move(w.out);
}

DistributedResult decode_result(std::string_view bytes) {
  Reader r(bytes);
  if (r.pod<std::uint64_t>() != kResultMagic) throw std::runtime_error("not a tmdfe result file");
  DistributedResult res;
  res.status = r.pod<int>();
  res.message = r.text();
  res.backend = r.text();
  res.modal = get_modal(r);
  res.solution = r.matrix();
  res.iterations = r.pod<int>();
  const auto n = r.pod<std::uint64_t>();
  if (n > 1u << 20) throw std::runtime_error("distributed result file: bad rank count");
  res.ranks.resize(n);
  for (RankFigures& f : res.ranks) f = r.pod<RankFigures>();
  for (PhaseTime* p : {&res.read, &res.partition, &res.assembly, &res.solve}) *p = r.phase();
  res.edge_cut = r.pod<Index>();
  r.end();
  return res;
}

}  // namespace tmdfe::solver
