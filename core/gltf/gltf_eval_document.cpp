#include "core/gltf/gltf_eval_document.h"

#include "core/frame/eval_document.h"
#include "core/gltf/gltf_frame_source.h"

namespace marionette::gltf {

io::EvalDocument GltfEvalDocument(const io::GltfScene& scene, const std::string& input_name,
                                  int animation, const std::vector<double>& times, int stride,
                                  bool with_vertices, int skin) {
  return frame::EvalDocumentOf(GltfFrameSource(scene, animation, skin),
                               {.input = input_name,
                                .times = times,
                                .stride = stride,
                                .with_vertices = with_vertices,
                                .frame = {}});
}

}  // namespace marionette::gltf
