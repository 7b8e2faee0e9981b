#pragma once
// NumPy .npy arrays of integers: the payload of a nuScenes panoptic .npz member. Reads what
// numpy writes for integer dtypes (format 1.0, 2.0 and 3.0, either byte order); writes format
// 1.0 the way numpy.save does, so numpy.load reads it back unchanged.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

// A decoded integer array; `values` in C order, `descr` as found in the header ('<u2', ...).
struct NpyIntArray {
  std::string descr;
  std::vector<std::size_t> shape;
  std::vector<int64_t> values;
};

// `origin` names the file (or archive member) in error messages.
Result<NpyIntArray> decodeNpy(const std::string& bytes, const std::string& origin);

// A 1-D little-endian uint16 array ('<u2', shape (N,)), header padded to 64 bytes.
std::string encodeNpyUint16(const std::vector<uint16_t>& values);

}  // namespace lps
