#pragma once
// Byte archives for checkpoints (docs/RELIABILITY.md): a class lists its persistent members
// once, in `template <class Archive> void persist(Archive& ar) { ar(a, b, c); }`, and the
// same list writes (ArchiveWriter) and reads (ArchiveReader) it. Arithmetic values, enums
// and trivially copyable records (Vec, ContactHistory, ...) are stored as their bytes;
// strings, vectors, optionals and arrays with their sizes; anything with persist() through
// it. A checkpoint is read back by the same build on the same machine type, so the bytes
// are native (the file header records the format version and the record sizes).
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace tdem {

template <class T, class Archive>
concept Persistent = requires(T& t, Archive& ar) {
  t.persist(ar);
};

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

class ArchiveWriter {
 public:
  template <class... T>
  void operator()(T&... values) {
    (put(values), ...);
  }
  const std::string& bytes() const { return m_bytes; }

  template <class T>
  void put(const T& v) {
    if constexpr (Persistent<T, ArchiveWriter>) {
      const_cast<T&>(v).persist(*this);  // persist() only reads through a writer
    } else if constexpr (std::is_same_v<T, std::string>) {
      put_size(v.size());
      m_bytes.append(v);
    } else if constexpr (IsVector<T>::value) {
      using E = typename T::value_type;
      static_assert(!std::is_same_v<E, bool>, "std::vector<bool> is not archived");
      put_size(v.size());
      if constexpr (std::is_trivially_copyable_v<E> && !Persistent<E, ArchiveWriter>)
        raw(v.data(), v.size() * sizeof(E));
      else
        for (const E& e : v) put(e);
    } else if constexpr (IsOptional<T>::value) {
      put(static_cast<std::uint8_t>(v.has_value()));
      if (v) put(*v);
    } else if constexpr (IsArray<T>::value) {
      for (const auto& e : v) put(e);
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "give the type a persist() member");
      raw(&v, sizeof(T));
    }
  }

 private:
  void put_size(std::size_t n) { put(static_cast<std::uint64_t>(n)); }
  void raw(const void* p, std::size_t n) { m_bytes.append(static_cast<const char*>(p), n); }
  std::string m_bytes;
};

/// Thrown when the bytes end early or hold an impossible size (a damaged checkpoint).
struct ArchiveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArchiveReader {
 public:
  ArchiveReader(const char* data, std::size_t size) : m_data(data), m_size(size) {}

  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }
  bool at_end() const { return m_pos == m_size; }

  template <class T>
  void get(T& v) {
    if constexpr (Persistent<T, ArchiveReader>) {
      v.persist(*this);
    } else if constexpr (std::is_same_v<T, std::string>) {
      const std::size_t n = get_size(1);
      v.assign(take(n), n);
    } else if constexpr (IsVector<T>::value) {
      using E = typename T::value_type;
      constexpr bool flat = std::is_trivially_copyable_v<E> && !Persistent<E, ArchiveReader>;
      const std::size_t n = get_size(flat ? sizeof(E) : 1);
      v.resize(n);
      if constexpr (flat) {
        if (n > 0) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(E)), n * sizeof(E));
      } else {
        for (E& e : v) get(e);
      }
    } else if constexpr (IsOptional<T>::value) {
      std::uint8_t has = 0;
      get(has);
      if (has) {
        if (!v) {
          if constexpr (std::is_default_constructible_v<typename T::value_type>)
            v.emplace();
          else
            throw ArchiveError("checkpoint holds a record this run does not set up");
        }
        get(*v);
      } else {
        v.reset();
      }
    } else if constexpr (IsArray<T>::value) {
      for (auto& e : v) get(e);
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "give the type a persist() member");
      std::memcpy(static_cast<void*>(&v), take(sizeof(T)), sizeof(T));
    }
  }

 private:
  /// A stored element count, checked against the bytes left (element_bytes each, at least).
  std::size_t get_size(std::size_t element_bytes) {
    std::uint64_t n = 0;
    get(n);
    if (element_bytes > 0 && n > (m_size - m_pos) / element_bytes)
      throw ArchiveError("checkpoint data is damaged (a stored size exceeds the file)");
    return static_cast<std::size_t>(n);
  }
  const char* take(std::size_t n) {
    if (n > m_size - m_pos) throw ArchiveError("checkpoint data ends early");
    const char* p = m_data + m_pos;
    m_pos += n;
    return p;
  }
  const char* m_data;
  std::size_t m_size;
  std::size_t m_pos = 0;
};

}  // namespace tdem
