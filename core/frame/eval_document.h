// The `marionette eval` document (io::EvalDocument) of any FrameSource.
#pragma once

#include <string>
#include <vector>

#include "core/frame/frame_source.h"
#include "core/io/eval_json_writer.h"

namespace marionette::frame {

struct EvalRequest {
  std::string input{};          // the input's file name, written as "input"
  std::vector<double> times{};  // seconds, one sample each; none = one rest sample
  int stride = 1;               // every stride-th vertex is written (≥ 1)
  bool with_vertices = true;
  FrameOptions frame{};  // how to skin (`skin` follows with_vertices)
};

// The header (bones, meshes) and samples of `source`, the samples evaluated on several threads
// (ParallelFor; `source` must be safe to evaluate concurrently, as its const methods are).
// *dqs_fallbacks (if given): the most vertices DQS skinned by LBS in one sample.
io::EvalDocument EvalDocumentOf(const FrameSource& source, const EvalRequest& request,
                                int* dqs_fallbacks = nullptr);

}  // namespace marionette::frame
