#pragma once
/// \file Plain values, strings, vectors and Eigen matrices to bytes and back, for the files
/// that processes of one build exchange (the PETSc backend's model, job and result). Native
/// byte order and sizes: not a storage format. Hand-written: a few dozen lines, and none of
/// the project's libraries writes Eigen matrices as raw bytes.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/types.h"

namespace tmdfe {

class ByteWriter {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  /// A vector of values copied byte for byte (the caller vouches they are plain).
  template <class T>
  void array(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out_.append(s);
  }
  void matrix(const Matrix& m) {
    pod<std::int64_t>(m.rows());
    pod<std::int64_t>(m.cols());
    out_.append(reinterpret_cast<const char*>(m.data()),
                sizeof(double) * static_cast<std::size_t>(m.size()));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

/// Reads what ByteWriter wrote; throws std::runtime_error("<what> truncated") and the like on
/// bytes that do not hold it.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string what) : b_(bytes), what_(std::move(what)) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  void array(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    if (n > left() / sizeof(T)) fail("truncated");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    if (n > left()) fail("truncated");
    std::string s(b_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  Matrix matrix() {
    const auto r = pod<std::int64_t>(), c = pod<std::int64_t>();
    if (r < 0 || c < 0 || (r > 0 && static_cast<std::uint64_t>(c) > left() / 8 / static_cast<std::uint64_t>(r))) {
      fail("truncated");
    }
    Matrix m(r, c);
    take(m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
    return m;
  }
  /// A column written with matrix(); empty for an empty matrix.
  Vector vector() {
    const Matrix m = matrix();
    if (m.cols() > 1) fail("holds a matrix where a vector belongs");
    return m.cols() == 1 ? Vector(m.col(0)) : Vector();
  }
  /// Throws unless every byte was read.
  void end() const {
    if (pos_ != b_.size()) fail("has trailing data");
  }

 private:
  [[noreturn]] void fail(const char* why) const { throw std::runtime_error(what_ + " " + why); }
  std::size_t left() const { return b_.size() - pos_; }
  void take(void* p, std::size_t n) {
    if (n > left()) fail("truncated");
    std::memcpy(p, b_.data() + pos_, n);
    pos_ += n;
  }
  std::string_view b_;
  std::string what_;
  std::size_t pos_ = 0;
};

}  // namespace tmdfe
