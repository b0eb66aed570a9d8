#include "core/base/affine_f.h"

namespace marionette {

AffineF AffineF::FromAffine(const Affine& t) {
  AffineF f = Identity();
  for (int i = 0; i < 3; ++i) {
    f.lo[i] = static_cast<float>(t.matrix()(i, 0));
    f.lo[4 + i] = static_cast<float>(t.matrix()(i, 1));
    f.hi[i] = static_cast<float>(t.matrix()(i, 2));
    f.hi[4 + i] = static_cast<float>(t.matrix()(i, 3));
  }
  return f;
}

Affine AffineF::ToAffine() const {
  Affine t = Affine::Identity();
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 3; ++i) t.matrix()(i, j) = (*this)(i, j);
  }
  return t;
}

void ToAffineF(const AffineList& transforms, AffineFList* out) {
  out->resize(transforms.size());
  for (size_t i = 0; i < transforms.size(); ++i) (*out)[i] = AffineF::FromAffine(transforms[i]);
}

AffineFList ToAffineF(const AffineList& transforms) {
  AffineFList out;
  ToAffineF(transforms, &out);
  return out;
}

}  // namespace marionette
