#pragma once
// The editing tools of the main window: the camera, or a shape that assigns labels.

#include <QString>

namespace lps {

enum class EditTool { kNavigate, kBrush, kPolygon, kBox, kFill };

// The tool's action in the window's action table (widgets/studio/MainWindowActions.cpp).
inline QString editToolActionId(EditTool tool) {
  return QString("EditTool%1Action").arg(static_cast<int>(tool));
}

// How a tool stroke reaches points: the brush size and which points count as under the shape.
struct ToolSettings {
  float brush_radius = 3.f;     // range-image pixels; the 3D brush uses 4x screen pixels
  bool visible_only = true;     // 3D tools: only the points the rendered depth shows
  bool include_hidden = false;  // range-image tools: also the points behind a pixel
};

}  // namespace lps
