// The typeface of every text in the figures: DejaVu Sans (Debian's fonts-dejavu-core), whose
// brackets read as brackets in "[m]" and which has the Greek letters and signs the labels use
// (φ, δ, σ, ε, °, –). VTK's embedded Arial stand-in has neither.
#pragma once

#include <vtkTextProperty.h>

namespace sphwall::render {

// Sets `text` to draw in the figures' typeface (size, colour and the rest untouched).
void use_figure_font(vtkTextProperty* text);

}  // namespace sphwall::render
