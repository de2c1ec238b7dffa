// Bytes of a simulation's state, as a checkpoint holds them: plain values and flat arrays
// copied as they lie in memory. Writer and reader have the same calls (value, array, text,
// texts, tag), so that a record's fields can be listed once, in a template over the stream,
// for both directions. The reader is only ever given bytes of the same build (the
// checkpoint file checks that), so layout and byte order match; it still checks every
// length, and a truncated or inconsistent state throws StateError instead of reading past
// the end.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace repose {

class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  void texts(const std::vector<std::string>& v) {
    value<std::uint64_t>(v.size());
    for (const auto& s : v) text(s);
  }
  // A short marker before each part: a reader out of step fails at the next part, naming it.
  void tag(const char* name) { text(name); }

  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(const std::string& bytes) : StateReader(bytes.data(), bytes.size()) {}
  StateReader(const char* data, std::size_t size) : data_(data), left_(size) {}

  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T>
  void value(T& v) {
    v = value<T>();
  }
  template <class T>
  void array(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = value<std::uint64_t>();
    if (n > left_ / (sizeof(T) > 0 ? sizeof(T) : 1)) throw StateError("state truncated");
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
  }
  std::string text() {
    const std::uint64_t n = value<std::uint64_t>();
    if (n > left_) throw StateError("state truncated");
    return std::string(take(n), n);
  }
  void text(std::string& s) { s = text(); }
  void texts(std::vector<std::string>& v) {
    const std::uint64_t n = value<std::uint64_t>();
    if (n > left_ / sizeof(std::uint64_t)) throw StateError("state truncated");
    v.resize(n);
    for (auto& s : v) s = text();
  }
  void tag(const char* name) {
    if (text() != name) throw StateError(std::string("state out of step at part '") + name + "'");
  }
  bool at_end() const { return left_ == 0; }

 private:
  const char* take(std::size_t n) {
    if (n > left_) throw StateError("state truncated");
    const char* p = data_;
    data_ += n;
    left_ -= n;
    return p;
  }
  const char* data_;
  std::size_t left_;
};

}  // namespace repose
