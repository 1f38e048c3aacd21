#include "render/velocity_arrows.hpp"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyphSource2D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <cmath>
#include <map>
#include <utility>

#include "render/particle_frame.hpp"

namespace sphwall::render {

namespace {
constexpr double kLeftOutBelow = 0.05;  // of the reference speed
constexpr double kArrowColour[3] = {0.05, 0.05, 0.05};
constexpr double kArrowSlimming = 0.7;  // of the thick arrow's width: lighter on dense fields

// A glyph filter drawing filled unit arrows along +x with their tails at the input points,
// scaled by |vector| clamped to [0, reference] so that `longest` is the reference's length.
vtkSmartPointer<vtkGlyph3D> make_arrow_glyphs(double longest) {
  vtkNew<vtkGlyphSource2D> arrow;
  arrow->SetGlyphTypeToThickArrow();
  arrow->FilledOn();
  arrow->SetCenter(0.5, 0.0, 0.0);
  vtkNew<vtkTransform> slimming;
  slimming->Scale(1.0, kArrowSlimming, 1.0);
  vtkNew<vtkTransformPolyDataFilter> slim_arrow;
  slim_arrow->SetTransform(slimming);
  slim_arrow->SetInputConnection(arrow->GetOutputPort());

  auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
  glyphs->SetSourceConnection(slim_arrow->GetOutputPort());
  glyphs->SetVectorModeToUseVector();
  glyphs->SetScaleModeToScaleByVector();
  glyphs->OrientOn();
  // Clamping maps |v| in the range to a scale in [0, 1]; the factor makes 1 `longest`.
  glyphs->ClampingOn();
  glyphs->SetScaleFactor(longest);
  glyphs->SetInputData(vtkSmartPointer<vtkPolyData>::New());  // nothing until update()
  return glyphs;
}

vtkSmartPointer<vtkActor> make_arrow_actor(vtkGlyph3D* glyphs) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(kArrowColour[0], kArrowColour[1], kArrowColour[2]);
  actor->GetProperty()->LightingOff();
  return actor;
}

// One point at `tail` with the vector (`speed`, 0, 0): the key's arrow at the reference speed.
vtkSmartPointer<vtkPolyData> key_point(const double tail[2], double speed) {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(tail[0], tail[1], 0.0);
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetNumberOfComponents(3);
  vectors->InsertNextTuple3(speed, 0.0, 0.0);
  auto key = vtkSmartPointer<vtkPolyData>::New();
  key->SetPoints(points);
  key->GetPointData()->SetVectors(vectors);
  return key;
}
}  // namespace

vtkSmartPointer<vtkPolyData> subsample_for_arrows(vtkPolyData* soil, double spacing,
                                                  double min_speed) {
  vtkDataArray* velocity = soil->GetPointData()->GetArray(kVelocityArray);
  struct Pick {
    vtkIdType id;
    double distance_squared;
  };
  // Ordered by cell so that the output order does not depend on the input order's accidents.
  std::map<std::pair<long, long>, Pick> picks;
  double x[3], v[3];
  for (vtkIdType i = 0; velocity && i < soil->GetNumberOfPoints(); ++i) {
    velocity->GetTuple(i, v);
    if (std::hypot(v[0], v[1], v[2]) <= min_speed) continue;
    soil->GetPoint(i, x);
    const long cx = std::lround(std::floor(x[0] / spacing));
    const long cy = std::lround(std::floor(x[1] / spacing));
    const double dx = x[0] - (static_cast<double>(cx) + 0.5) * spacing;
    const double dy = x[1] - (static_cast<double>(cy) + 0.5) * spacing;
    const double d2 = dx * dx + dy * dy;
    auto [it, inserted] = picks.try_emplace({cx, cy}, Pick{i, d2});
    if (!inserted && d2 < it->second.distance_squared) it->second = {i, d2};
  }

  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName(kVelocityArray);
  vectors->SetNumberOfComponents(3);
  for (const auto& [cell, pick] : picks) {
    points->InsertNextPoint(soil->GetPoint(pick.id));
    vectors->InsertNextTuple(velocity->GetTuple(pick.id));
  }
  auto arrows = vtkSmartPointer<vtkPolyData>::New();
  arrows->SetPoints(points);
  arrows->GetPointData()->SetVectors(vectors);
  return arrows;
}

VelocityArrows::VelocityArrows(const ArrowLayout& layout)
    : layout_(layout),
      field_glyphs_(make_arrow_glyphs(layout.longest)),
      key_glyph_(make_arrow_glyphs(layout.longest)),
      arrows_(make_arrow_actor(field_glyphs_)),
      key_arrow_(make_arrow_actor(key_glyph_)),
      key_label_(vtkSmartPointer<vtkTextActor>::New()) {
  vtkTextProperty* text = key_label_->GetTextProperty();
  text->SetFontSize(layout.font_size);
  text->SetColor(0.0, 0.0, 0.0);
  text->SetVerticalJustificationToCentered();
  key_label_->SetDisplayPosition(static_cast<int>(layout.key_label_px[0]),
                                 static_cast<int>(layout.key_label_px[1]));
}

void VelocityArrows::update(vtkPolyData* soil, double reference_speed) {
  field_glyphs_->SetRange(0.0, reference_speed);
  field_glyphs_->SetInputData(
      subsample_for_arrows(soil, layout_.spacing, kLeftOutBelow * reference_speed));
  key_glyph_->SetRange(0.0, reference_speed);
  key_glyph_->SetInputData(key_point(layout_.key_tail, reference_speed));
  key_label_->SetInput(fmt::format("{:g} m/s", reference_speed).c_str());
}

}  // namespace sphwall::render
