#include "core/file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace si {

Expected<std::string> ReadFile(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return Error{path.string() + ": file not found"};
  if (!std::filesystem::is_regular_file(status)) return Error{path.string() + ": not a regular file"};
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error{path.string() + ": cannot read size: " + ec.message()};
  if (size > max_bytes) {
    return Error{path.string() + ": file is " + std::to_string(size) + " bytes, more than the " +
                 std::to_string(max_bytes) + " accepted"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open: " + std::strerror(errno)};
  std::string bytes(size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) return Error{path.string() + ": short read"};
  return bytes;
}

Status WriteFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{tmp.string() + ": cannot create: " + std::strerror(errno)};
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) return Error{tmp.string() + ": write failed: " + std::strerror(errno)};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Error{path.string() + ": cannot rename from temporary file: " + ec.message()};
  }
  return Ok{};
}

}  // namespace si
