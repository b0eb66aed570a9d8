#include "core/frame/eval_document.h"

#include <algorithm>
#include <vector>

#include "core/base/parallel_for.h"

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
  if (request.times.empty()) {
    Frame frame = source.Rest(options);
    if (dqs_fallbacks != nullptr) *dqs_fallbacks = frame.dqs_fallbacks;
    document.samples.push_back(ToSample(std::move(frame), request.stride));
    document.samples.back().rest = true;
    return document;
  }
  // One sample per time, split over threads by sample (each is evaluated on its own, so the
  // document is the same on any number of threads).
  const int count = static_cast<int>(request.times.size());
  document.samples.resize(request.times.size());
  std::vector<int> fallbacks(request.times.size(), 0);
  ParallelFor(count, 1, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const size_t k = static_cast<size_t>(i);
      Frame frame = source.At(request.times[k], options);
      fallbacks[k] = frame.dqs_fallbacks;
      document.samples[k] = ToSample(std::move(frame), request.stride);
      document.samples[k].time = request.times[k];
    }
  });
  if (dqs_fallbacks != nullptr)
    *dqs_fallbacks = *std::max_element(fallbacks.begin(), fallbacks.end());
  return document;
}

}  // namespace marionette::frame
