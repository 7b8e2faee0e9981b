#include "inference/EfficientLpsConfig.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace lps::inference {

std::string toString(RangeFusionMode mode) {
  switch (mode) {
    case RangeFusionMode::kNone:
      return "none";
    case RangeFusionMode::kAdditive:
      return "additive";
    case RangeFusionMode::kConcatenative:
      return "concatenative";
    case RangeFusionMode::kFusion:
      return "fusion";
  }
  return "fusion";
}

bool parseRangeFusionMode(const std::string& name, RangeFusionMode& mode) {
  for (RangeFusionMode m : {RangeFusionMode::kNone, RangeFusionMode::kAdditive,
                            RangeFusionMode::kConcatenative, RangeFusionMode::kFusion}) {
    if (toString(m) == name) {
      mode = m;
      return true;
    }
  }
  return false;
}

std::vector<int> EfficientLpsConfig::stuffClasses() const {
  std::vector<int> stuff;
  for (int c = 1; c < num_classes; ++c) {
    if (std::find(thing_classes.begin(), thing_classes.end(), c) == thing_classes.end()) {
      stuff.push_back(c);
    }
  }
  return stuff;
}

EfficientLpsConfig EfficientLpsConfig::b5() { return EfficientLpsConfig(); }

EfficientLpsConfig EfficientLpsConfig::lite() {
  EfficientLpsConfig c;
  c.preset = "lite";
  // The scan is unfolded straight to the network's input size: no resize on the CPU path.
  c.projection_rows = 64;
  c.projection_width = 1024;
  c.input_height = 64;
  c.input_width = 1024;
  c.pcm_channels = 16;
  c.encoder_width = 0.5;
  c.encoder_depth = 0.5;
  c.fpn_channels = 64;
  c.dpc_channels = 64;
  c.dpc_range_channels = 32;
  c.lsfe_channels = 64;
  c.lsfe_out_channels = 32;
  // A 64 x 1024 image is a quarter of 256 x 4096 on each side: anchors and RoI levels shrink.
  c.anchor_scale = 4.0;
  c.roi_canonical_size = 16.0;
  c.box_head_channels = 256;
  c.mask_head_channels = 64;
  c.mask_head_convs = 2;
  return c;
}

Result<EfficientLpsConfig> EfficientLpsConfig::fromPreset(const std::string& name) {
  if (name == "b5") return b5();
  if (name == "lite") return lite();
  return badInput("unknown model preset '" + name + "' (expected lite or b5)");
}

std::string EfficientLpsConfig::toJson() const {
  nlohmann::json j;
  j["preset"] = preset;
  j["projection_rows"] = projection_rows;
  j["projection_width"] = projection_width;
  j["input_height"] = input_height;
  j["input_width"] = input_width;
  j["num_classes"] = num_classes;
  j["thing_classes"] = thing_classes;
  j["use_proximity_conv"] = use_proximity_conv;
  j["pcm_search_grid"] = pcm_search_grid;
  j["pcm_kernel"] = pcm_kernel;
  j["pcm_channels"] = pcm_channels;
  j["encoder_width"] = encoder_width;
  j["encoder_depth"] = encoder_depth;
  j["use_range_encoder"] = use_range_encoder;
  j["ren_width"] = ren_width;
  j["ren_depth"] = ren_depth;
  j["fpn_channels"] = fpn_channels;
  j["range_fusion"] = toString(range_fusion);
  j["range_guided_heads"] = range_guided_heads;
  j["dpc_channels"] = dpc_channels;
  j["dpc_range_channels"] = dpc_range_channels;
  j["lsfe_channels"] = lsfe_channels;
  j["lsfe_out_channels"] = lsfe_out_channels;
  j["rlsfe_max_dilation"] = rlsfe_max_dilation;
  j["rdpc_max_dilation"] = rdpc_max_dilation;
  j["anchor_scale"] = anchor_scale;
  j["anchor_ratios"] = anchor_ratios;
  j["anchor_strides"] = anchor_strides;
  j["box_head_channels"] = box_head_channels;
  j["mask_head_channels"] = mask_head_channels;
  j["mask_head_convs"] = mask_head_convs;
  j["box_roi_size"] = box_roi_size;
  j["mask_roi_size"] = mask_roi_size;
  j["roi_sampling_ratio"] = roi_sampling_ratio;
  j["roi_canonical_size"] = roi_canonical_size;
  return j.dump();
}

namespace {

// Reads `key` into `value` when present; a present key of the wrong type is an error.
template <class T>
void readKey(const nlohmann::json& j, const char* key, T& value, std::string& error) {
  if (!error.empty() || !j.contains(key)) return;
  try {
    value = j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    error = std::string("architecture key '") + key + "' has the wrong type";
  }
}

}  // namespace

Result<EfficientLpsConfig> EfficientLpsConfig::fromJson(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return badInput(std::string("architecture is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) return badInput("architecture JSON is not an object");
  // The keys toJson writes are the known ones: a misspelt or foreign key would otherwise be
  // dropped silently and the network built with that option's default.
  const nlohmann::json known = nlohmann::json::parse(EfficientLpsConfig().toJson());
  for (const auto& item : j.items()) {
    if (!known.contains(item.key())) {
      std::string names;
      for (const auto& k : known.items()) names += (names.empty() ? "" : ", ") + k.key();
      return badInput("architecture key '" + item.key() + "' is unknown (known keys: " + names +
                      ")");
    }
  }
  EfficientLpsConfig c;
  std::string e;
  std::string fusion = toString(c.range_fusion);
  readKey(j, "preset", c.preset, e);
  readKey(j, "projection_rows", c.projection_rows, e);
  readKey(j, "projection_width", c.projection_width, e);
  readKey(j, "input_height", c.input_height, e);
  readKey(j, "input_width", c.input_width, e);
  readKey(j, "num_classes", c.num_classes, e);
  readKey(j, "thing_classes", c.thing_classes, e);
  readKey(j, "use_proximity_conv", c.use_proximity_conv, e);
  readKey(j, "pcm_search_grid", c.pcm_search_grid, e);
  readKey(j, "pcm_kernel", c.pcm_kernel, e);
  readKey(j, "pcm_channels", c.pcm_channels, e);
  readKey(j, "encoder_width", c.encoder_width, e);
  readKey(j, "encoder_depth", c.encoder_depth, e);
  readKey(j, "use_range_encoder", c.use_range_encoder, e);
  readKey(j, "ren_width", c.ren_width, e);
  readKey(j, "ren_depth", c.ren_depth, e);
  readKey(j, "fpn_channels", c.fpn_channels, e);
  readKey(j, "range_fusion", fusion, e);
  readKey(j, "range_guided_heads", c.range_guided_heads, e);
  readKey(j, "dpc_channels", c.dpc_channels, e);
  readKey(j, "dpc_range_channels", c.dpc_range_channels, e);
  readKey(j, "lsfe_channels", c.lsfe_channels, e);
  readKey(j, "lsfe_out_channels", c.lsfe_out_channels, e);
  readKey(j, "rlsfe_max_dilation", c.rlsfe_max_dilation, e);
  readKey(j, "rdpc_max_dilation", c.rdpc_max_dilation, e);
  readKey(j, "anchor_scale", c.anchor_scale, e);
  readKey(j, "anchor_ratios", c.anchor_ratios, e);
  readKey(j, "anchor_strides", c.anchor_strides, e);
  readKey(j, "box_head_channels", c.box_head_channels, e);
  readKey(j, "mask_head_channels", c.mask_head_channels, e);
  readKey(j, "mask_head_convs", c.mask_head_convs, e);
  readKey(j, "box_roi_size", c.box_roi_size, e);
  readKey(j, "mask_roi_size", c.mask_roi_size, e);
  readKey(j, "roi_sampling_ratio", c.roi_sampling_ratio, e);
  readKey(j, "roi_canonical_size", c.roi_canonical_size, e);
  if (!e.empty()) return badInput(e);
  if (!parseRangeFusionMode(fusion, c.range_fusion)) {
    return badInput("unknown range_fusion '" + fusion + "'");
  }
  const std::string problem = c.validate();
  if (!problem.empty()) return badInput("architecture: " + problem);
  return c;
}

std::string EfficientLpsConfig::validate() const {
  if (input_height < 32 || input_width < 32) return "input size must be at least 32 x 32";
  if (projection_rows < 1 || projection_width < 1) return "projection size must be positive";
  if (num_classes < 2) return "num_classes must be at least 2";
  for (int t : thing_classes) {
    if (t <= 0 || t >= num_classes) return "thing class " + std::to_string(t) + " out of range";
  }
  if (thing_classes.empty()) return "at least one thing class is needed";
  if (pcm_kernel < 1 || pcm_kernel % 2 == 0 || pcm_search_grid % 2 == 0 ||
      pcm_search_grid < pcm_kernel) {
    return "proximity grid must be odd and at least the kernel size";
  }
  if (encoder_width <= 0 || encoder_depth <= 0 || ren_width <= 0 || ren_depth <= 0) {
    return "scaling coefficients must be positive";
  }
  if (fpn_channels < 1 || dpc_channels < 1 || dpc_range_channels < 1 || lsfe_channels < 1 ||
      lsfe_out_channels < 1 || box_head_channels < 1 || mask_head_channels < 1) {
    return "channel counts must be positive";
  }
  if (anchor_strides.size() != 4) return "anchor_strides needs one stride per pyramid level (4)";
  if (anchor_ratios.empty() || anchor_scale <= 0) return "anchors need a scale and ratios";
  if (box_roi_size < 1 || mask_roi_size < 1 || roi_sampling_ratio < 1) {
    return "RoI sizes must be positive";
  }
  return "";
}

}  // namespace lps::inference
