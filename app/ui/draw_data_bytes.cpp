#include "app/ui/draw_data_bytes.h"

#include <type_traits>

namespace marionette::app {
namespace {

template <typename T>
void Put(const T& value, std::string* bytes) {
  static_assert(std::is_trivially_copyable_v<T>);
  bytes->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
void PutVector(const ImVector<T>& v, std::string* bytes) {
  Put(v.Size, bytes);
  if (v.Size > 0) {
    bytes->append(reinterpret_cast<const char*>(v.Data), sizeof(T) * static_cast<size_t>(v.Size));
  }
}

void PutCommand(const ImDrawCmd& cmd, std::string* bytes) {
  Put(cmd.ClipRect, bytes);
  Put(cmd.TextureId, bytes);
  Put(cmd.VtxOffset, bytes);
  Put(cmd.IdxOffset, bytes);
  Put(cmd.ElemCount, bytes);
  Put(cmd.UserCallback, bytes);
  Put(cmd.UserCallbackData, bytes);
}

}  // namespace

void AppendDrawDataBytes(const ImDrawData& data, std::string* bytes) {
  Put(data.DisplayPos, bytes);
  Put(data.DisplaySize, bytes);
  Put(data.FramebufferScale, bytes);
  Put(data.CmdListsCount, bytes);
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    PutVector(list.VtxBuffer, bytes);
    PutVector(list.IdxBuffer, bytes);
    Put(list.CmdBuffer.Size, bytes);
    for (const ImDrawCmd& cmd : list.CmdBuffer) PutCommand(cmd, bytes);
  }
}

}  // namespace marionette::app
