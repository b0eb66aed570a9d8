#include "core/io/zip_writer.h"

#include <cstdint>
#include <limits>

#include "core/base/crc32.h"

namespace marionette::io {
namespace {

void Put16(std::string* out, std::uint32_t v) {
  out->push_back(static_cast<char>(v & 0xFF));
  out->push_back(static_cast<char>((v >> 8) & 0xFF));
}

void Put32(std::string* out, std::uint32_t v) {
  Put16(out, v & 0xFFFF);
  Put16(out, v >> 16);
}

constexpr std::uint32_t kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01
constexpr std::uint32_t kVersion = 20;                       // 2.0: stored members

// The fields local and central headers share: version needed, flags, method (0 = stored), time,
// date, CRC-32, compressed and uncompressed sizes, name length.
void PutCommon(std::string* out, const ZipMember& m, std::uint32_t crc) {
  Put16(out, kVersion);
  Put16(out, 0);
  Put16(out, 0);
  Put16(out, 0);
  Put16(out, kDosDate);
  Put32(out, crc);
  Put32(out, static_cast<std::uint32_t>(m.data.size()));
  Put32(out, static_cast<std::uint32_t>(m.data.size()));
  Put16(out, static_cast<std::uint32_t>(m.name.size()));
}

}  // namespace

Result<std::string> WriteZipStored(const std::vector<ZipMember>& members) {
  constexpr std::uint64_t kLimit = std::numeric_limits<std::uint32_t>::max();
  if (members.size() > 0xFFFF) return Error{"a zip archive holds at most 65535 members"};
  std::string out, directory;
  for (const ZipMember& m : members) {
    if (m.data.size() >= kLimit || out.size() + m.data.size() + 30 + m.name.size() >= kLimit) {
      return Error{m.name + ": the archive would reach 4 GiB (zip64 is not written)"};
    }
    const std::uint32_t crc = Crc32(m.data);
    const std::uint32_t offset = static_cast<std::uint32_t>(out.size());
    Put32(&out, 0x04034b50);  // local file header
    PutCommon(&out, m, crc);
    Put16(&out, 0);  // extra field length
    out += m.name;
    out += m.data;
    Put32(&directory, 0x02014b50);  // central directory header
    Put16(&directory, kVersion);    // version made by
    PutCommon(&directory, m, crc);
    Put16(&directory, 0);  // extra field length
    Put16(&directory, 0);  // comment length
    Put16(&directory, 0);  // disk number
    Put16(&directory, 0);  // internal attributes
    Put32(&directory, 0);  // external attributes
    Put32(&directory, offset);
    directory += m.name;
  }
  const std::uint32_t directory_offset = static_cast<std::uint32_t>(out.size());
  out += directory;
  Put32(&out, 0x06054b50);  // end of central directory
  Put16(&out, 0);
  Put16(&out, 0);
  Put16(&out, static_cast<std::uint32_t>(members.size()));
  Put16(&out, static_cast<std::uint32_t>(members.size()));
  Put32(&out, static_cast<std::uint32_t>(directory.size()));
  Put32(&out, directory_offset);
  Put16(&out, 0);  // comment length
  return out;
}

}  // namespace marionette::io
