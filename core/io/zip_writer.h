// A zip archive of stored (uncompressed) members, as NumPy's .npz files are: local file headers,
// the data, a central directory and its end record (PKWARE APPNOTE 6.3, version 2.0 features
// only; no zip64, so each member and the whole archive stay below 4 GiB). Times are 1980-01-01
// 00:00, so the same members give the same bytes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/base/result.h"

namespace marionette::io {

struct ZipMember {
  std::string name;  // path inside the archive, '/'-separated
  std::string data;
};

// The archive's bytes; an error when a member or the archive reaches 4 GiB or there are more
// than 65 535 members.
Result<std::string> WriteZipStored(const std::vector<ZipMember>& members);

}  // namespace marionette::io
