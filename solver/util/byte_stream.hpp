// A flat byte string of plain values and double arrays, and its reader:
// the idiom of the checkpoint file (run/checkpoint.cpp). Both have
// value() / array() / vector() / raw() of the same names, so that one
// function template can list a state for writing and for reading. array()
// and vector() carry their length (an int64 before the values); raw() does
// not (its length is known from before). The reader throws TruncatedBytes
// on a short string and on an array of another length.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace bubblebed {

struct TruncatedBytes : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  template <class T>
  void value(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void raw(const T* a, std::size_t n) {
    out_.append(reinterpret_cast<const char*>(a), n * sizeof(T));
  }
  void array(const double* a, std::size_t n) {
    value(static_cast<std::int64_t>(n));
    raw(a, n);
  }
  void vector(const std::vector<double>& v) { array(v.data(), v.size()); }
  void bytes(const std::string& b) {
    value(static_cast<std::int64_t>(b.size()));
    out_.append(b);
  }
  const std::string& str() const { return out_; }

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
  template <class T>
  void value(T& v) { v = get<T>(); }
  template <class T>
  void raw(T* a, std::size_t n) { take(a, n * sizeof(T)); }
  // An array of exactly n doubles.
  void array(double* a, std::size_t n) {
    if (get<std::int64_t>() != static_cast<std::int64_t>(n))
      throw TruncatedBytes("an array of another size (another grid or case?)");
    raw(a, n);
  }
  void vector(std::vector<double>& v) {
    const auto n = get<std::int64_t>();
    if (n < 0 || static_cast<std::size_t>(n) > (in_.size() - pos_) / sizeof(double))
      throw TruncatedBytes("file ends early (truncated?)");
    v.resize(static_cast<std::size_t>(n));
    raw(v.data(), v.size());
  }
  bool at_end() const { return pos_ == in_.size(); }
  std::size_t left() const { return in_.size() - pos_; }

 private:
  void take(void* dst, std::size_t bytes) {
    if (bytes > in_.size() - pos_) throw TruncatedBytes("file ends early (truncated?)");
    std::memcpy(dst, in_.data() + pos_, bytes);
    pos_ += bytes;
  }
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace bubblebed
