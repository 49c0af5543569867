// Sliders that drag relative to where they are grabbed (as Blender's number fields): a press
// never makes the value jump to the cursor; dragging the widget's width sweeps the whole
// range (on a log scale for wide ranges); Alt slows it down, Shift speeds it up; Ctrl+click
// or a double click types a value. A fill shows where the value sits in its range.
// Every slider of the editor's look (parameters, focal length, blendshape weights) is one.
#pragma once

namespace eyetooth::editor {

// clamp false: typed values may leave [lo, hi] (the drag stays within it).
bool relativeSlider(const char* id, float* v, float lo, float hi, const char* format, bool log, bool clamp = true);
bool relativeSliderInt(const char* id, int* v, int lo, int hi);
// Where v sits in [lo, hi] on the drag's scale, 0..1 (the fill).
float sliderFraction(float v, float lo, float hi, bool log);

}  // namespace eyetooth::editor
