// The byte-level reading and writing of the messages processes exchange
// (TrianglePacket, ProcessGrids): plain arrays in memory order, each read
// checked against the bytes left.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace slv
{
namespace wire
{
template<class T>
inline void put(std::vector<unsigned char>& out, const T* data, std::size_t n)
{
  static_assert(std::is_trivially_copyable_v<T>);
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  out.insert(out.end(), bytes, bytes + n * sizeof(T));
}
template<class T>
inline void putValue(std::vector<unsigned char>& out, const T& v)
{
  put(out, &v, 1);
}
template<class T>
inline void putArray(std::vector<unsigned char>& out, const std::vector<T>& v)
{
  putValue(out, static_cast<std::uint64_t>(v.size()));
  put(out, v.data(), v.size());
}

/// A bounds-checked reader: every read fails once the input is short.
struct Reader
{
  const unsigned char* p;
  std::size_t left;
  bool ok = true;

  template<class T>
  bool value(T& v)
  {
    if (!ok || left < sizeof(T))
      return ok = false;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    left -= sizeof(T);
    return true;
  }
  template<class T>
  bool array(std::vector<T>& v)
  {
    std::uint64_t n = 0;
    if (!value(n) || n > left / sizeof(T)) // the count cannot exceed the bytes left
      return ok = false;
    v.resize(static_cast<std::size_t>(n));
    if (n)
      std::memcpy(v.data(), p, n * sizeof(T));
    p += n * sizeof(T);
    left -= n * sizeof(T);
    return true;
  }
};
inline void putString(std::vector<unsigned char>& out, const std::string& s)
{
  putValue(out, static_cast<std::uint64_t>(s.size()));
  put(out, s.data(), s.size());
}

inline bool readString(Reader& in, std::string& s)
{
  std::vector<char> chars;
  if (!in.array(chars))
    return false;
  s.assign(chars.begin(), chars.end());
  return true;
}
} // namespace wire
} // namespace slv
