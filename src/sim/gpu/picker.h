#pragma once
// Picking without readback (docs/DESIGN.md section 3). The pick record is a 48-byte GPU buffer
// (PickRecord in records.h, shaders/common/pick_record.glsl): `shown` is the searched point nearest
// to the mouse ray (perpendicular distance, points in front of the origin only, ties to the lowest
// index), `index` the simulation point dragged (the same one, or the one carrying it in a search
// among shown vertices), `depth` the shown point's ray parameter t at the moment of the pick (m),
// found = 1 once a point was found; then the offset and centre written by drag_centroid.comp
// (offsetSet = 0 until the grab's first substep). FORCE reads it through view() (RGBA32UI, three texels) and pulls the dragged
// neighbourhood's centre towards origin + direction * depth + offset.
#include "gl/handles.h"
#include "sim/gpu/passes.h"

#include <cstdint>

namespace mfem::sim::gpu {

class Picker {
 public:
  Picker();  // throws gl::ShaderError
  // Three compute dispatches (no readback): fills the record for the ray from the nearest of
  // `count` positions of `searched`; a nearest point farther than maxDistance (m) from the ray is
  // not picked. direction must be unit length. carrier: searched holds shown vertices, each
  // carried by the simulation point carrier names (R32UI), whose positions `simulation` holds.
  void find(const gl::Texture& searched, GLsizei count, const glm::vec3& origin, const glm::vec3& direction,
            float maxDistance, const gl::Texture* carrier = nullptr, const gl::Texture* simulation = nullptr) const;
  // Writes the record directly (an upload): `index` at ray depth `depth`, found = 1; newGrab also
  // clears the offset, so the next centroid dispatch takes it anew.
  void set(std::uint32_t index, float depth, bool newGrab) const;
  void clear() const;  // found = 0, index = none, no offset
  const gl::Buffer& record() const { return record_; }
  const gl::Texture& view() const { return view_; }

 private:
  gl::Program program_;
  GLint origin_, direction_, count_, stage_, maxDistance_, carried_;
  gl::Buffer record_;
  gl::Texture view_;
};

}  // namespace mfem::sim::gpu
