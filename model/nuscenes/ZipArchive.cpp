#include "model/nuscenes/ZipArchive.h"

#include <zip.h>

#include <memory>

namespace lps {
namespace {

// 2000-01-01 00:00 UTC: any fixed time after the DOS epoch (1980) in every time zone.
constexpr time_t kMemberTime = 946684800;

std::string errorText(zip_error_t* error) { return zip_error_strerror(error); }

struct ArchiveCloser {
  void operator()(zip_t* archive) const { zip_discard(archive); }
};
using ArchivePtr = std::unique_ptr<zip_t, ArchiveCloser>;

struct FileCloser {
  void operator()(zip_file_t* file) const { zip_fclose(file); }
};

// Opens bytes as a read-only archive, checking the central directory against local headers.
Result<ArchivePtr> openArchive(const std::string& bytes, const std::string& origin) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (!source) {
    const std::string what = errorText(&error);
    zip_error_fini(&error);
    return internalError(origin + ": cannot read as a zip archive: " + what);
  }
  zip_t* archive = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  if (!archive) {
    zip_source_free(source);
    const std::string what = errorText(&error);
    zip_error_fini(&error);
    return badInput(origin + ": not a valid zip (.npz) archive: " + what);
  }
  zip_error_fini(&error);
  return ArchivePtr(archive);
}

}  // namespace

Result<std::string> readZipMember(const std::string& archive_bytes, const std::string& member,
                                  const std::string& origin) {
  auto archive = openArchive(archive_bytes, origin);
  if (!archive) return archive.error();
  zip_t* za = archive->get();
  const zip_int64_t index = zip_name_locate(za, member.c_str(), 0);
  if (index < 0) {
    // Name what is there: a user who saved under another key can see it at once.
    std::string names;
    const zip_int64_t n = zip_get_num_entries(za, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
      const char* name = zip_get_name(za, static_cast<zip_uint64_t>(i), 0);
      names += std::string(names.empty() ? "" : ", ") + (name ? name : "?");
    }
    return badInput(origin + ": archive has no member '" + member +
                    "' (it holds: " + (names.empty() ? "nothing" : names) + ")");
  }
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(za, static_cast<zip_uint64_t>(index), 0, &stat) != 0 ||
      !(stat.valid & ZIP_STAT_SIZE)) {
    return badInput(origin + ": cannot read the size of member '" + member +
                    "': " + zip_strerror(za));
  }
  // Deflate expands at most about 1032:1; a larger declared size is a corrupt or hostile
  // entry, refused before allocating for it.
  if (stat.size > 1032 * static_cast<zip_uint64_t>(archive_bytes.size()) + 1024) {
    return badInput(origin + ": member '" + member + "' declares " + std::to_string(stat.size) +
                    " bytes, more than a " + std::to_string(archive_bytes.size()) +
                    "-byte archive can hold");
  }
  std::unique_ptr<zip_file_t, FileCloser> file(
      zip_fopen_index(za, static_cast<zip_uint64_t>(index), 0));
  if (!file) {
    return badInput(origin + ": cannot open member '" + member + "': " + zip_strerror(za));
  }
  std::string data(static_cast<std::size_t>(stat.size), '\0');
  zip_uint64_t got = 0;
  while (got < stat.size) {
    const zip_int64_t n = zip_fread(file.get(), &data[got], stat.size - got);
    if (n < 0) {
      return badInput(origin + ": member '" + member +
                      "' is corrupt: " + zip_file_strerror(file.get()));
    }
    if (n == 0) break;
    got += static_cast<zip_uint64_t>(n);
  }
  // Reading on to the end is what makes libzip compare the CRC.
  char extra = 0;
  const zip_int64_t tail = zip_fread(file.get(), &extra, 1);
  if (tail < 0) {
    return badInput(origin + ": member '" + member +
                    "' is corrupt: " + zip_file_strerror(file.get()));
  }
  if (got != stat.size || tail != 0) {
    return badInput(origin + ": member '" + member + "' does not hold the " +
                    std::to_string(stat.size) + " bytes its directory entry declares");
  }
  return data;
}

Result<std::string> buildZipArchive(
    const std::vector<std::pair<std::string, std::string>>& members) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* target = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!target) {
    const std::string what = errorText(&error);
    zip_error_fini(&error);
    return internalError("cannot create an in-memory zip archive: " + what);
  }
  zip_source_keep(target);  // the finished bytes are read from it after zip_close
  zip_t* za = zip_open_from_source(target, ZIP_TRUNCATE, &error);
  if (!za) {
    const std::string what = errorText(&error);
    zip_error_fini(&error);
    zip_source_free(target);
    zip_source_free(target);
    return internalError("cannot create an in-memory zip archive: " + what);
  }
  zip_error_fini(&error);
  auto fail = [&](const std::string& what) -> Result<std::string> {
    const std::string message = what + ": " + zip_strerror(za);
    zip_discard(za);
    zip_source_free(target);
    return internalError("building a zip archive: " + message);
  };
  for (const auto& [name, bytes] : members) {
    zip_source_t* source = zip_source_buffer(za, bytes.data(), bytes.size(), 0);
    if (!source) return fail("member " + name);
    const zip_int64_t index = zip_file_add(za, name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      return fail("member " + name);
    }
    const auto i = static_cast<zip_uint64_t>(index);
    if (zip_set_file_compression(za, i, ZIP_CM_DEFLATE, 0) != 0 ||
        zip_file_set_mtime(za, i, kMemberTime, 0) != 0) {
      return fail("member " + name);
    }
  }
  if (zip_close(za) != 0) return fail("writing the archive");

  std::string out;
  bool ok = zip_source_open(target) == 0;
  if (ok) {
    ok = zip_source_seek(target, 0, SEEK_END) == 0;
    const zip_int64_t size = ok ? zip_source_tell(target) : -1;
    ok = ok && size >= 0 && zip_source_seek(target, 0, SEEK_SET) == 0;
    if (ok) {
      out.resize(static_cast<std::size_t>(size));
      ok = zip_source_read(target, out.data(), out.size()) == size;
    }
    zip_source_close(target);
  }
  zip_source_free(target);
  if (!ok) return internalError("building a zip archive: cannot read back the archive bytes");
  return out;
}

}  // namespace lps
