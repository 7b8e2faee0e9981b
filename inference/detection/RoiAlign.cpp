#include "inference/detection/RoiAlign.h"

#include <torch/torch.h>

#include <algorithm>
#include <vector>

namespace lps::inference {

namespace {

// Bilinear corner indices and weights of the samples along one axis.
struct AxisSamples {
  torch::Tensor low, high;      // R x N int64
  torch::Tensor low_w, high_w;  // R x N, zero for samples outside the map
};

AxisSamples sampleAxis(const torch::Tensor& start, const torch::Tensor& length, int64_t bins,
                       int64_t ratio, int64_t size) {
  const int64_t n = bins * ratio;
  // Position of sample j in units of bins: bin j / ratio plus the sample's centre offset.
  torch::Tensor steps = torch::arange(n, start.options());
  torch::Tensor in_bins = torch::floor_divide(steps, ratio) +
                          (torch::remainder(steps, ratio) + 0.5) / static_cast<double>(ratio);
  torch::Tensor c = start.unsqueeze(1) + in_bins.unsqueeze(0) * (length / bins).unsqueeze(1);
  torch::Tensor valid = ((c >= -1.0) & (c <= static_cast<double>(size))).to(c.scalar_type());
  c = c.clamp_min(0);
  torch::Tensor low = torch::floor(c);
  torch::Tensor at_edge = low >= static_cast<double>(size - 1);
  low = torch::where(at_edge, torch::full_like(low, static_cast<double>(size - 1)), low);
  c = torch::where(at_edge, low, c);
  torch::Tensor high = torch::where(at_edge, low, low + 1);
  torch::Tensor frac = c - low;
  return {low.to(torch::kLong), high.to(torch::kLong), (1 - frac) * valid, frac * valid};
}

torch::Tensor roiAlignChunk(const torch::Tensor& flat, int64_t h, int64_t w,
                            const torch::Tensor& rois, const RoiAlignOptions& o) {
  const int64_t r = rois.size(0), c = flat.size(1), p = o.output_size, s = o.sampling_ratio;
  const double scale = o.spatial_scale;
  torch::Tensor batch = rois.select(1, 0).to(torch::kLong);
  torch::Tensor x1 = rois.select(1, 1) * scale - 0.5, y1 = rois.select(1, 2) * scale - 0.5;
  torch::Tensor rw = (rois.select(1, 3) - rois.select(1, 1)) * scale;
  torch::Tensor rh = (rois.select(1, 4) - rois.select(1, 2)) * scale;
  const AxisSamples ys = sampleAxis(y1, rh, p, s, h);
  const AxisSamples xs = sampleAxis(x1, rw, p, s, w);
  torch::Tensor base = (batch * h * w).view({r, 1, 1});
  torch::Tensor out = torch::zeros({r, p * s, p * s, c}, flat.options());
  for (int cy = 0; cy < 2; ++cy) {
    const torch::Tensor& yi = cy ? ys.high : ys.low;
    const torch::Tensor& wy = cy ? ys.high_w : ys.low_w;
    for (int cx = 0; cx < 2; ++cx) {
      const torch::Tensor& xi = cx ? xs.high : xs.low;
      const torch::Tensor& wx = cx ? xs.high_w : xs.low_w;
      torch::Tensor index = base + yi.unsqueeze(2) * w + xi.unsqueeze(1);  // R x Ny x Nx
      torch::Tensor weight = wy.unsqueeze(2) * wx.unsqueeze(1);
      out = out + flat.index_select(0, index.reshape({-1})).view({r, p * s, p * s, c}) *
                      weight.unsqueeze(-1);
    }
  }
  return out.view({r, p, s, p, s, c}).mean({2, 4}).permute({0, 3, 1, 2}).contiguous();
}

// Inference path: the same sampling as plain loops over a channels-last copy of the map.
torch::Tensor roiAlignLoops(const torch::Tensor& features, const torch::Tensor& rois,
                            const RoiAlignOptions& o) {
  const int64_t c = features.size(1), h = features.size(2), w = features.size(3);
  const int64_t p = o.output_size, s = o.sampling_ratio, r = rois.size(0);
  torch::Tensor f = features.detach().to(torch::kFloat).permute({0, 2, 3, 1}).contiguous();
  torch::Tensor boxes = rois.detach().to(torch::kFloat).contiguous();
  torch::Tensor out = torch::zeros({r, p, p, c}, torch::kFloat);
  const float* fp = f.data_ptr<float>();
  const float* bp = boxes.data_ptr<float>();
  float* op = out.data_ptr<float>();
  struct Tap {
    int64_t low, high;
    float low_w, high_w;
  };
  auto tap = [](double v, int64_t size) {
    if (v < -1.0 || v > static_cast<double>(size)) return Tap{0, 0, 0.f, 0.f};
    v = std::max(v, 0.0);
    int64_t low = static_cast<int64_t>(v);
    if (low >= size - 1) return Tap{size - 1, size - 1, 1.f, 0.f};
    const float frac = static_cast<float>(v - low);
    return Tap{low, low + 1, 1.f - frac, frac};
  };
  std::vector<Tap> ys(p * s), xs(p * s);
  const float norm = 1.f / static_cast<float>(s * s);
  for (int64_t i = 0; i < r; ++i) {
    const float* roi = bp + 5 * i;
    const int64_t batch = static_cast<int64_t>(roi[0]);
    const double x1 = roi[1] * o.spatial_scale - 0.5, y1 = roi[2] * o.spatial_scale - 0.5;
    const double bin_w = (roi[3] - roi[1]) * o.spatial_scale / p;
    const double bin_h = (roi[4] - roi[2]) * o.spatial_scale / p;
    for (int64_t j = 0; j < p * s; ++j) {
      const double in_bins = j / s + (j % s + 0.5) / s;
      ys[j] = tap(y1 + in_bins * bin_h, h);
      xs[j] = tap(x1 + in_bins * bin_w, w);
    }
    const float* fb = fp + batch * h * w * c;
    for (int64_t py = 0; py < p; ++py) {
      for (int64_t px = 0; px < p; ++px) {
        float* acc = op + ((i * p + py) * p + px) * c;
        for (int64_t iy = 0; iy < s; ++iy) {
          const Tap& ty = ys[py * s + iy];
          for (int64_t ix = 0; ix < s; ++ix) {
            const Tap& tx = xs[px * s + ix];
            const float wts[4] = {ty.low_w * tx.low_w, ty.low_w * tx.high_w, ty.high_w * tx.low_w,
                                  ty.high_w * tx.high_w};
            const int64_t at[4] = {ty.low * w + tx.low, ty.low * w + tx.high, ty.high * w + tx.low,
                                   ty.high * w + tx.high};
            for (int q = 0; q < 4; ++q) {
              if (wts[q] == 0.f) continue;
              const float* src = fb + at[q] * c;
              const float wq = wts[q] * norm;
              for (int64_t ch = 0; ch < c; ++ch) acc[ch] += wq * src[ch];
            }
          }
        }
      }
    }
  }
  return out.permute({0, 3, 1, 2}).contiguous().to(features.options());
}

}  // namespace

torch::Tensor roiAlign(const torch::Tensor& features, const torch::Tensor& rois,
                       const RoiAlignOptions& options) {
  const int64_t b = features.size(0), c = features.size(1), h = features.size(2),
                w = features.size(3);
  const int64_t p = options.output_size;
  if (rois.size(0) == 0) return torch::zeros({0, c, p, p}, features.options());
  // Gradients need the tensor-op path; without them the loops are an order of magnitude faster.
  const bool needs_grad =
      torch::GradMode::is_enabled() && (features.requires_grad() || rois.requires_grad());
  if (!needs_grad && features.device().is_cpu()) return roiAlignLoops(features, rois, options);
  torch::Tensor flat = features.permute({0, 2, 3, 1}).reshape({b * h * w, c});
  torch::Tensor r = rois.to(features.scalar_type());
  // Chunks bound the temporary sample tensor (R x (S*s)^2 x C).
  const int64_t chunk = 256;
  std::vector<torch::Tensor> parts;
  for (int64_t begin = 0; begin < r.size(0); begin += chunk) {
    parts.push_back(roiAlignChunk(flat, h, w, r.slice(0, begin, begin + chunk), options));
  }
  return parts.size() == 1 ? parts[0] : torch::cat(parts, 0);
}

torch::Tensor roiLevels(const torch::Tensor& rois, double canonical_size, int64_t levels) {
  torch::Tensor size = torch::sqrt(
      ((rois.select(1, 3) - rois.select(1, 1)) * (rois.select(1, 4) - rois.select(1, 2)))
          .clamp_min(1e-6));
  torch::Tensor level = torch::floor(torch::log2(size / canonical_size + 1e-6));
  return level.clamp(0, levels - 1).to(torch::kLong);
}

torch::Tensor multiLevelRoiAlign(const std::vector<torch::Tensor>& pyramid,
                                 const std::vector<int>& strides, const torch::Tensor& rois,
                                 int64_t output_size, int64_t sampling_ratio,
                                 double canonical_size) {
  const int64_t levels = static_cast<int64_t>(pyramid.size());
  const int64_t c = pyramid[0].size(1);
  torch::Tensor out =
      torch::zeros({rois.size(0), c, output_size, output_size}, pyramid[0].options());
  if (rois.size(0) == 0) return out;
  torch::Tensor level = roiLevels(rois, canonical_size, levels);
  for (int64_t l = 0; l < levels; ++l) {
    torch::Tensor index = torch::nonzero(level == l).view({-1});
    if (index.numel() == 0) continue;
    torch::Tensor pooled = roiAlign(pyramid[l], rois.index_select(0, index),
                                    RoiAlignOptions()
                                        .setOutputSize(output_size)
                                        .setSpatialScale(1.0 / strides[l])
                                        .setSamplingRatio(sampling_ratio));
    out = out.index_copy(0, index, pooled);
  }
  return out;
}

}  // namespace lps::inference
