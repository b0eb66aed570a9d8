#include "core/io/key_handles_json.h"

#include <optional>
#include <string>
#include <vector>

#include "core/animation/key_handles.h"
#include "core/base/format_number.h"

namespace marionette::io {
namespace {

using animation::ChannelHandles;
using animation::HandleOffset;
using animation::HandleType;

void WriteSide(std::string_view name, HandleType type, const HandleOffset& offset,
               JsonWriter* json) {
  if (!!animation::IsComputedHandle(type)) return;
  json->Key(name).BeginArray().Number(offset.dt).Number(offset.dv).EndArray();
}

Result<HandleType> ReadType(const JsonValue& value) {
  Result<std::string> name = value.String();
  if (!name.ok()) return name.error();
  HandleType type;
  if (!animation::ParseHandleType(*name, &type)) {
    return value.ErrorAt("unknown handle type " + JsonString(*name) +
                         " (expected \"auto-clamped\", \"auto\", \"vector\", \"aligned\" or "
                         "\"free\")");
  }
  return type;
}

// The side `name` ("in" or "out") of one channel's object: [dt, dv] for a stored type, absent
// for a computed one.
Result<HandleOffset> ReadSide(const JsonValue& channel, std::string_view name, HandleType type) {
  const std::optional<JsonValue> member = channel.Find(name);
  if (!!animation::IsComputedHandle(type)) {
    if (!member) return HandleOffset{};
    return member->ErrorAt(std::string(animation::HandleTypeName(type)) +
                           " sides are computed from the keys and store no offset");
  }
  if (!member) return channel.Get(name).error();
  Result<std::vector<JsonValue>> elements = member->Elements(2);
  if (!elements.ok()) return elements.error();
  Result<double> dt = (*elements)[0].Number();
  if (!dt.ok()) return dt.error();
  Result<double> dv = (*elements)[1].Number();
  if (!dv.ok()) return dv.error();
  const bool in = name == "in";
  if (in ? *dt > 0 : *dt < 0) {
    return (*elements)[0].ErrorAt(
        in ? "an in-handle points back in time: dt must be ≤ 0 (got " + FormatNumber(*dt) + ")"
           : "an out-handle points forward in time: dt must be ≥ 0 (got " + FormatNumber(*dt) +
                 ")");
  }
  return HandleOffset{*dt, *dv};
}

Result<ChannelHandles> ReadChannel(const JsonValue& channel) {
  Result<JsonValue> types = channel.Get("type");
  if (!types.ok()) return types.error();
  Result<std::vector<JsonValue>> names = types->Elements(2);
  if (!names.ok()) return names.error();
  ChannelHandles handles;
  Result<HandleType> in_type = ReadType((*names)[0]);
  if (!in_type.ok()) return in_type.error();
  Result<HandleType> out_type = ReadType((*names)[1]);
  if (!out_type.ok()) return out_type.error();
  handles.in_type = *in_type;
  handles.out_type = *out_type;
  Result<HandleOffset> in = ReadSide(channel, "in", handles.in_type);
  if (!in.ok()) return in.error();
  Result<HandleOffset> out = ReadSide(channel, "out", handles.out_type);
  if (!out.ok()) return out.error();
  handles.in = *in;
  handles.out = *out;
  return handles;
}

}  // namespace

bool HasKeyHandles(const animation::Key& key) {
  for (const ChannelHandles& handles : key.handles) {
    if (handles != ChannelHandles{}) return true;
  }
  return false;
}

void WriteKeyHandles(const animation::Key& key, JsonWriter* json) {
  json->Key("handles").BeginArray();
  for (const ChannelHandles& handles : key.handles) {
    json->BeginObject().Key("type").BeginArray();
    json->String(animation::HandleTypeName(handles.in_type));
    json->String(animation::HandleTypeName(handles.out_type)).EndArray();
    WriteSide("in", handles.in_type, handles.in, json);
    WriteSide("out", handles.out_type, handles.out, json);
    json->EndObject();
  }
  json->EndArray();
}

Status ReadKeyHandles(const JsonValue& value, animation::Key* key) {
  const std::optional<JsonValue> member = value.Find("handles");
  if (!member) return Status::Ok();
  Result<std::vector<JsonValue>> channels = member->Elements(3);
  if (!channels.ok()) return channels.error();
  for (size_t c = 0; c < 3; ++c) {
    Result<ChannelHandles> handles = ReadChannel((*channels)[c]);
    if (!handles.ok()) return handles.error();
    key->handles[c] = *handles;
  }
  return Status::Ok();
}

}  // namespace marionette::io
