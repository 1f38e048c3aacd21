// Velocity arrows over the soil: 2D arrow glyphs at a subsample of the particles, one per
// cell of a square grid, so that the field reads at a glance whatever the particle count, and
// a key arrow that gives their scale.
//
// Arrow lengths are scaled frame by frame (to the frame's reference speed, see
// arrow_reference_speed) so that slow late motion still shows its pattern; the key states the
// scale of each frame, the colours compare between frames.
#pragma once

#include <vtkActor.h>
#include <vtkGlyph3D.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

namespace sphwall::render {

// In each grid cell of side `spacing` (m, cells anchored at the origin so they stay put from
// frame to frame) the soil particle nearest the cell centre, if it moves faster than
// `min_speed` (m/s). Keeps the "velocity" vectors.
vtkSmartPointer<vtkPolyData> subsample_for_arrows(vtkPolyData* soil, double spacing,
                                                  double min_speed);

struct ArrowLayout {
  double spacing;          // m, grid cell side: one arrow per cell at most
  double longest;          // m, length of an arrow at the reference speed (and above)
  double key_tail[2];      // m, where the key arrow starts (in the image margin)
  double key_label_px[2];  // pixels, where the key's text starts
  int font_size;
};

class VelocityArrows {
 public:
  explicit VelocityArrows(const ArrowLayout& layout);

  vtkActor* arrows() const { return arrows_; }
  vtkActor* key_arrow() const { return key_arrow_; }
  vtkTextActor* key_label() const { return key_label_; }

  // Arrows of `soil` scaled to `reference_speed` (m/s): arrows under 5 % of it are left out,
  // so that soil at rest stays clean.
  void update(vtkPolyData* soil, double reference_speed);

 private:
  ArrowLayout layout_;
  vtkSmartPointer<vtkGlyph3D> field_glyphs_;
  vtkSmartPointer<vtkGlyph3D> key_glyph_;
  vtkSmartPointer<vtkActor> arrows_;
  vtkSmartPointer<vtkActor> key_arrow_;
  vtkSmartPointer<vtkTextActor> key_label_;
};

}  // namespace sphwall::render
