// A flat byte string of plain values and double arrays: the payload of a
// run checkpoint (checkpoint.hpp). The reader throws on a short string.
// Both have value() / array() / vector() of the same names, so that one
// function template can list a state for writing and for reading.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace bubblebed {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_array(const double* a, std::size_t n) {
    put(static_cast<std::int64_t>(n));
    out_.append(reinterpret_cast<const char*>(a), n * sizeof(double));
  }
  void put_vector(const std::vector<double>& v) { put_array(v.data(), v.size()); }
  const std::string& bytes() const { return out_; }

  template <class T>
  void value(const T& v) { put(v); }
  void array(const double* a, std::size_t n) { put_array(a, n); }
  void vector(const std::vector<double>& v) { put_vector(v); }

 private:
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  template <class T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  // An array of exactly n doubles (throws on another length).
  void get_array(double* a, std::size_t n) {
    if (get<std::int64_t>() != static_cast<std::int64_t>(n))
      throw std::runtime_error("checkpoint payload: array of another size (another grid or case?)");
    take(a, n * sizeof(double));
  }
  void get_vector(std::vector<double>& v) {
    const auto n = get<std::int64_t>();
    if (n < 0 || static_cast<std::size_t>(n) * sizeof(double) > in_.size() - pos_)
      throw std::runtime_error("checkpoint payload: truncated");
    v.resize(static_cast<std::size_t>(n));
    take(v.data(), v.size() * sizeof(double));
  }
  bool at_end() const { return pos_ == in_.size(); }

  template <class T>
  void value(T& v) { v = get<T>(); }
  void array(double* a, std::size_t n) { get_array(a, n); }
  void vector(std::vector<double>& v) { get_vector(v); }

 private:
  void take(void* dst, std::size_t bytes) {
    if (bytes > in_.size() - pos_) throw std::runtime_error("checkpoint payload: truncated");
    std::memcpy(dst, in_.data() + pos_, bytes);
    pos_ += bytes;
  }
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace bubblebed
