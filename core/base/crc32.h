// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF), the
// checksum of zip members (core/io/zip_writer.h). Crc32("123456789") = 0xCBF43926.
#pragma once

#include <cstdint>
#include <string_view>

namespace marionette {

std::uint32_t Crc32(std::string_view bytes);

}  // namespace marionette
