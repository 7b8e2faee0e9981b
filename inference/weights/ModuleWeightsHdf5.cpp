#include "inference/weights/ModuleWeightsHdf5.h"

#include <H5Cpp.h>
#include <torch/torch.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "model/io/AtomicFile.h"

namespace lps::inference {

namespace {

std::vector<std::pair<std::string, torch::Tensor>> namedTensors(const torch::nn::Module& module) {
  std::vector<std::pair<std::string, torch::Tensor>> all;
  for (const auto& p : module.named_parameters(true)) all.emplace_back(p.key(), p.value());
  for (const auto& b : module.named_buffers(true)) all.emplace_back(b.key(), b.value());
  return all;
}

std::string shapeText(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

void writeStringAttribute(H5::H5File& file, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, std::max<size_t>(1, value.size()));
  H5::Attribute a = file.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value.empty() ? std::string(" ") : value);
}

template <class T>
void writeArrayAttribute(H5::H5File& file, const std::string& name, const H5::PredType& type,
                         const T* values, hsize_t count) {
  H5::Attribute a = file.createAttribute(name, type, H5::DataSpace(1, &count));
  a.write(type, values);
}

Result<std::string> readStringAttribute(const H5::H5File& file, const std::string& name,
                                        const std::string& path) {
  if (!file.attrExists(name)) return badInput(path + ": missing root attribute '" + name + "'");
  H5::Attribute a = file.openAttribute(name);
  std::string value;
  a.read(a.getStrType(), value);
  return value;
}

template <class T, size_t N>
Status readArrayAttribute(const H5::H5File& file, const std::string& name, const H5::PredType& type,
                          std::array<T, N>& out, const std::string& path) {
  if (!file.attrExists(name)) return badInput(path + ": missing root attribute '" + name + "'");
  H5::Attribute a = file.openAttribute(name);
  if (a.getSpace().getSimpleExtentNpoints() != static_cast<hssize_t>(N)) {
    return badInput(path + ": root attribute '" + name + "' must hold " + std::to_string(N) +
                    " values");
  }
  a.read(type, out.data());
  return Status::ok();
}

}  // namespace

Status saveWeights(const std::string& path, const torch::nn::Module& module,
                   const WeightsMetadata& metadata) {
  H5::Exception::dontPrint();
  try {
    // Built in memory (core driver, no backing store) and written with one atomic replace.
    H5::FileAccPropList access;
    access.setCore(1 << 20, false);
    H5::H5File file("lps-weights-in-memory.h5", H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT,
                    access);
    for (const auto& [name, value] : namedTensors(module)) {
      torch::Tensor t = value.detach().to(torch::kCPU).contiguous();
      std::vector<hsize_t> dims(t.sizes().begin(), t.sizes().end());
      H5::DataSpace space = dims.empty()
                                ? H5::DataSpace(H5S_SCALAR)
                                : H5::DataSpace(static_cast<int>(dims.size()), dims.data());
      if (t.scalar_type() == torch::kLong) {
        H5::DataSet d = file.createDataSet(name, H5::PredType::STD_I64LE, space);
        d.write(t.data_ptr<int64_t>(), H5::PredType::NATIVE_INT64);
      } else {
        torch::Tensor f = t.to(torch::kFloat).contiguous();
        H5::DataSet d = file.createDataSet(name, H5::PredType::IEEE_F32LE, space);
        d.write(f.data_ptr<float>(), H5::PredType::NATIVE_FLOAT);
      }
    }
    const int version = metadata.format_version;
    writeArrayAttribute(file, "format_version", H5::PredType::NATIVE_INT, &version, 1);
    writeStringAttribute(file, "architecture", metadata.architecture_json);
    writeStringAttribute(file, "schema_name", metadata.schema_name);
    writeStringAttribute(file, "class_names", nlohmann::json(metadata.class_names).dump());
    writeArrayAttribute(file, "input_mean", H5::PredType::NATIVE_FLOAT, metadata.mean.data(), 5);
    writeArrayAttribute(file, "input_std", H5::PredType::NATIVE_FLOAT, metadata.std.data(), 5);
    const int size[2] = {metadata.input_height, metadata.input_width};
    writeArrayAttribute(file, "input_size", H5::PredType::NATIVE_INT, size, 2);
    writeStringAttribute(file, "provenance", metadata.provenance);
    file.flush(H5F_SCOPE_GLOBAL);
    const ssize_t bytes = H5Fget_file_image(file.getId(), nullptr, 0);
    if (bytes <= 0) return internalError("could not build the HDF5 image of " + path);
    std::vector<char> image(static_cast<size_t>(bytes));
    H5Fget_file_image(file.getId(), image.data(), image.size());
    file.close();
    return writeFileAtomically(path, image.data(), image.size());
  } catch (const H5::Exception& e) {
    return internalError("writing weights " + path + ": " + e.getDetailMsg());
  }
}

namespace {

Result<H5::H5File> openWeights(const std::string& path) {
  H5::Exception::dontPrint();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return badInput("weights file " + path + " not found");
  }
  try {
    if (!H5::H5File::isHdf5(path)) return badInput(path + " is not an HDF5 weights file");
    return H5::H5File(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    return badInput(path + " is not a readable HDF5 weights file (" + e.getDetailMsg() + ")");
  }
}

}  // namespace

Result<WeightsMetadata> readWeightsMetadata(const std::string& path) {
  auto opened = openWeights(path);
  if (!opened) return opened.error();
  const H5::H5File& file = *opened;
  try {
    WeightsMetadata m;
    std::array<int, 1> version{};
    if (Status s =
            readArrayAttribute(file, "format_version", H5::PredType::NATIVE_INT, version, path);
        !s) {
      return s.error();
    }
    m.format_version = version[0];
    if (m.format_version != kWeightsFormatVersion) {
      return badInput(path + ": weights format version " + std::to_string(m.format_version) +
                      " is not supported (expected " + std::to_string(kWeightsFormatVersion) + ")");
    }
    auto architecture = readStringAttribute(file, "architecture", path);
    if (!architecture) return architecture.error();
    m.architecture_json = *architecture;
    auto schema = readStringAttribute(file, "schema_name", path);
    if (!schema) return schema.error();
    m.schema_name = *schema;
    auto classes = readStringAttribute(file, "class_names", path);
    if (!classes) return classes.error();
    try {
      m.class_names = nlohmann::json::parse(*classes).get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception&) {
      return badInput(path + ": root attribute 'class_names' is not a JSON list of names");
    }
    if (Status s = readArrayAttribute(file, "input_mean", H5::PredType::NATIVE_FLOAT, m.mean, path);
        !s) {
      return s.error();
    }
    if (Status s = readArrayAttribute(file, "input_std", H5::PredType::NATIVE_FLOAT, m.std, path);
        !s) {
      return s.error();
    }
    std::array<int, 2> size{};
    if (Status s = readArrayAttribute(file, "input_size", H5::PredType::NATIVE_INT, size, path);
        !s) {
      return s.error();
    }
    m.input_height = size[0];
    m.input_width = size[1];
    auto provenance = readStringAttribute(file, "provenance", path);
    if (!provenance) return provenance.error();
    m.provenance = *provenance;
    return m;
  } catch (const H5::Exception& e) {
    return badInput(path + ": unreadable weights metadata (" + e.getDetailMsg() + ")");
  }
}

Status loadWeights(const std::string& path, torch::nn::Module& module) {
  auto opened = openWeights(path);
  if (!opened) return opened.error();
  const H5::H5File& file = *opened;
  try {
    const auto expected = namedTensors(module);
    std::set<std::string> known;
    std::vector<torch::Tensor> loaded;
    for (const auto& [name, target] : expected) {
      known.insert(name);
      const std::vector<int64_t> want(target.sizes().begin(), target.sizes().end());
      if (!file.nameExists(name)) {
        return badInput(path + ": missing weights '" + name + "' (expected shape " +
                        shapeText(want) + ")");
      }
      H5::DataSet d = file.openDataSet(name);
      H5::DataSpace space = d.getSpace();
      std::vector<hsize_t> dims(static_cast<size_t>(space.getSimpleExtentNdims()));
      if (!dims.empty()) space.getSimpleExtentDims(dims.data());
      const std::vector<int64_t> found(dims.begin(), dims.end());
      if (found != want) {
        return badInput(path + ": weights '" + name + "' has shape " + shapeText(found) +
                        ", expected " + shapeText(want));
      }
      const bool integer = target.scalar_type() == torch::kLong;
      if ((d.getTypeClass() == H5T_INTEGER) != integer) {
        return badInput(path + ": weights '" + name + "' must be " +
                        (integer ? "an integer" : "a float") + " dataset");
      }
      torch::Tensor value = torch::empty(want, integer ? torch::kLong : torch::kFloat);
      if (integer) {
        d.read(value.data_ptr<int64_t>(), H5::PredType::NATIVE_INT64);
      } else {
        d.read(value.data_ptr<float>(), H5::PredType::NATIVE_FLOAT);
      }
      loaded.push_back(value);
    }
    const hsize_t objects = file.getNumObjs();
    for (hsize_t i = 0; i < objects; ++i) {
      const std::string name = file.getObjnameByIdx(i);
      if (!known.count(name)) {
        return badInput(path + ": unexpected weights '" + name +
                        "' (not part of this architecture)");
      }
    }
    torch::NoGradGuard no_grad;
    for (size_t i = 0; i < expected.size(); ++i) {
      torch::Tensor target = expected[i].second;
      target.copy_(loaded[i].to(target.scalar_type()));
    }
    return Status::ok();
  } catch (const H5::Exception& e) {
    return badInput(path + ": corrupt weights file (" + e.getDetailMsg() + ")");
  }
}

}  // namespace lps::inference
