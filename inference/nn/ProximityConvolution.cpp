#include "inference/nn/ProximityConvolution.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "inference/nn/ConvBnAct.h"

namespace lps::inference {

ProximityNeighbours findProximityNeighbours(const torch::Tensor& range_in, int64_t search_grid,
                                            int64_t kernel) {
  TORCH_CHECK(range_in.dim() == 4 && range_in.size(1) == 1, "range must be B x 1 x H x W");
  TORCH_CHECK(search_grid % 2 == 1 && kernel % 2 == 1 && search_grid >= kernel,
              "proximity grid and kernel must be odd, grid >= kernel");
  // The selection is not differentiable, so it runs as a plain loop (much faster than topk over
  // an unfolded tensor on a CPU).
  torch::Tensor range = range_in.detach().to(torch::kFloat).contiguous();
  const int64_t b = range.size(0), h = range.size(2), w = range.size(3), hw = h * w;
  const int64_t k = kernel * kernel;
  const int half = static_cast<int>(search_grid / 2), kernel_half = static_cast<int>(kernel / 2);
  torch::Tensor pixel = torch::empty({b, k, hw}, torch::kLong);
  torch::Tensor valid = torch::empty({b, k, hw}, torch::kFloat);
  const float* r = range.data_ptr<float>();
  int64_t* pp = pixel.data_ptr<int64_t>();
  float* vp = valid.data_ptr<float>();
  struct Candidate {
    float distance;
    int order;  // row-major cell index: makes the sort deterministic on ties
    int64_t pixel;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(search_grid * search_grid);
  for (int64_t bi = 0; bi < b; ++bi) {
    const float* rb = r + bi * hw;
    int64_t* pb = pp + bi * k * hw;
    float* vb = vp + bi * k * hw;
    for (int64_t y = 0; y < h; ++y) {
      for (int64_t x = 0; x < w; ++x) {
        const int64_t p = y * w + x;
        const float centre = rb[p];
        candidates.clear();
        if (centre <= 0) {
          // Empty centre: the regular kernel x kernel grid, as a plain convolution.
          for (int dy = -kernel_half; dy <= kernel_half; ++dy) {
            for (int dx = -kernel_half; dx <= kernel_half; ++dx) {
              const int64_t yy = y + dy, xx = x + dx;
              const bool inside = yy >= 0 && yy < h && xx >= 0 && xx < w;
              candidates.push_back({0.f, 0, inside ? yy * w + xx : -1});
            }
          }
        } else {
          int order = 0;
          for (int dy = -half; dy <= half; ++dy) {
            for (int dx = -half; dx <= half; ++dx, ++order) {
              const int64_t yy = y + dy, xx = x + dx;
              if (yy < 0 || yy >= h || xx < 0 || xx >= w) continue;
              const int64_t q = yy * w + xx;
              if (q == p) {
                candidates.push_back({-1.f, order, q});  // the centre always comes first
              } else if (rb[q] > 0) {
                candidates.push_back({std::fabs(rb[q] - centre), order, q});
              }
            }
          }
          const auto closer = [](const Candidate& a, const Candidate& c) {
            return a.distance < c.distance || (a.distance == c.distance && a.order < c.order);
          };
          const size_t take = std::min<size_t>(k, candidates.size());
          std::partial_sort(candidates.begin(), candidates.begin() + take, candidates.end(),
                            closer);
          candidates.resize(take);
          // Fewer than k real neighbours: the rest are empty picks that add nothing.
          while (static_cast<int64_t>(candidates.size()) < k) candidates.push_back({0.f, 0, -1});
        }
        for (int64_t j = 0; j < k; ++j) {
          const bool real =
              candidates[j].pixel >= 0 && (centre <= 0 ? rb[candidates[j].pixel] > 0 : true);
          pb[j * hw + p] = candidates[j].pixel >= 0 ? candidates[j].pixel : p;
          vb[j * hw + p] = real ? 1.f : 0.f;
        }
      }
    }
  }
  return {pixel.to(range_in.device()), valid.to(range_in.options())};
}

torch::Tensor gatherProximityNeighbours(const torch::Tensor& x, const ProximityNeighbours& n) {
  const int64_t b = x.size(0), c = x.size(1), hw = x.size(2) * x.size(3);
  const int64_t k = n.pixel.size(1);
  // One flat index per (image, channel, neighbour, pixel); take() is much faster on a CPU than
  // index_select or gather along the pixel axis.
  torch::Tensor base = (torch::arange(b * c, n.pixel.options()) * hw).view({b, c, 1});
  torch::Tensor index = n.pixel.reshape({b, 1, k * hw}) + base;
  torch::Tensor gathered = x.contiguous().take(index).view({b, c, k, hw});
  return gathered * n.valid.view({b, 1, k, hw});
}

ProximityConvolutionImpl::ProximityConvolutionImpl(const ProximityConvOptions& o) : options(o) {
  weight = register_parameter(
      "weight", torch::empty({o.out_channels(), o.in_channels(), o.kernel(), o.kernel()}));
  torch::nn::init::xavier_uniform_(weight);
  bn = register_module("bn", torch::nn::BatchNorm2d(o.out_channels()));
}

torch::Tensor ProximityConvolutionImpl::convolve(const torch::Tensor& x,
                                                 const torch::Tensor& range) {
  const int64_t b = x.size(0), h = x.size(2), w = x.size(3);
  const ProximityNeighbours n =
      findProximityNeighbours(range, options.search_grid(), options.kernel());
  torch::Tensor gathered = gatherProximityNeighbours(x, n);  // B x C x k x HW
  torch::Tensor flat = gathered.reshape({b, -1, h * w});
  torch::Tensor y = torch::matmul(weight.reshape({options.out_channels(), -1}), flat);
  return y.view({b, options.out_channels(), h, w});
}

torch::Tensor ProximityConvolutionImpl::forward(const torch::Tensor& x,
                                                const torch::Tensor& range) {
  return leakyRelu(bn(convolve(x, range)));
}

}  // namespace lps::inference
