#include "core/frame/eval_document.h"

#include <algorithm>

namespace marionette::frame {
namespace {

MatX3d EveryKthRow(const MatX3d& rows, int k) {
  MatX3d out((rows.rows() + k - 1) / k, 3);
  for (Eigen::Index i = 0; i < out.rows(); ++i) out.row(i) = rows.row(i * k);
  return out;
}

io::EvalSample ToSample(Frame frame, int stride) {
  io::EvalSample sample;
  sample.bone_transforms = std::move(frame.transforms);
  sample.tips = std::move(frame.tips);
  for (const MatX3d& positions : frame.positions) {
    sample.positions.push_back(EveryKthRow(positions, stride));
  }
  return sample;
}

}  // namespace

io::EvalDocument EvalDocumentOf(const FrameSource& source, const EvalRequest& request,
                                int* dqs_fallbacks) {
  io::EvalDocument document;
  document.input = request.input;
  document.stride = request.stride;
  document.with_vertices = request.with_vertices;
  document.bones = source.Bones();
  document.meshes = source.Meshes();
  FrameOptions options = request.frame;
  options.skin = request.with_vertices;
  int most_fallbacks = 0;
  const auto add = [&](Frame frame) {
    most_fallbacks = std::max(most_fallbacks, frame.dqs_fallbacks);
    document.samples.push_back(ToSample(std::move(frame), request.stride));
  };
  if (request.times.empty()) {
    add(source.Rest(options));
    document.samples.back().rest = true;
  }
  for (const double t : request.times) {
    add(source.At(t, options));
    document.samples.back().time = t;
  }
  if (dqs_fallbacks != nullptr) *dqs_fallbacks = most_fallbacks;
  return document;
}

}  // namespace marionette::frame
