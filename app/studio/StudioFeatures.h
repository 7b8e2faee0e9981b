#pragma once
// The features of lps-studio, installed into a main window's menus: the window itself knows none
// of them (they see it as a StudioHost), so that which features a studio has is decided here.

#include "model/schema/LabelSchema.h"
#include "widgets/studio/MainWindow.h"

namespace lps {

// Problems (Edit), aggregation (View), the Review menu (failure review, curation, the project
// database), pre-labelling (Model, with LPS_WITH_INFERENCE) and the Assist menu.
void installStudioFeatures(MainWindow& window);

// lps-studio's window: the main window with every feature installed.
class LpsStudioWindow : public MainWindow {
 public:
  explicit LpsStudioWindow(LabelSchema schema, StudioOptions options = StudioOptions(),
                           QWidget* parent = nullptr)
      : MainWindow(std::move(schema), std::move(options), &installStudioFeatures, parent) {}
};

}  // namespace lps
