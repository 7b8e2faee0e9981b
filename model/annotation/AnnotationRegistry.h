#pragma once
// Who holds the AnnotationDocument of a scan: one document per label file, whichever windows
// show it. Windows take a shared document from here and observe it; the document lives while a
// window holds it, so an edit in one window is at once the labels of every other window, and a
// save from either writes the one document (whose disk stamp then knows its own write).
//
// Undo across windows: a document has one history. An edit from the aggregated window is one
// step of each scan it touched (and one group step there); the main window's undo on that scan
// undoes it there too, after which the aggregated window refuses to undo its group step (the
// scan's history no longer matches it) instead of undoing the wrong edit.
//
// Not thread safe: used from the UI thread (a loader makes documents off it and adopts them here).

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/annotation/AnnotationDocument.h"
#include "model/core/Result.h"

namespace lps {

// A change of a shared document, with the label path it was shared for (its scan's label file,
// also after a Save As to another path).
using RegistryListener = std::function<void(const std::string& label_path, const DocumentChange&)>;

class AnnotationRegistry {
 public:
  AnnotationRegistry();
  ~AnnotationRegistry();
  AnnotationRegistry(const AnnotationRegistry&) = delete;
  AnnotationRegistry& operator=(const AnnotationRegistry&) = delete;

  // The document some window holds for this label file, else null.
  std::shared_ptr<AnnotationDocument> find(const std::string& label_path) const;
  // The document held for `document`'s label file when there is one (the caller drops its own),
  // else `document`, which is shared from now on. Fails when the held one has another number of
  // points (the scan is not the same). A document without a label path is not shared.
  Result<std::shared_ptr<AnnotationDocument>> adopt(std::shared_ptr<AnnotationDocument> document);
  // The held document, else the one `make` builds (only called when none is held).
  Result<std::shared_ptr<AnnotationDocument>> acquire(
      const std::string& label_path, std::size_t point_count,
      const std::function<Result<AnnotationDocument>()>& make);
  // Documents held by some window now.
  std::size_t size() const;

  // Every edit, undo, redo, recovery and save of every shared document.
  int addListener(RegistryListener listener);
  void removeListener(int id);

  // The key of a label file: its canonical path (the file need not exist).
  static std::string keyOf(const std::string& label_path);

 private:
  struct Listeners;
  struct Entry {
    std::weak_ptr<AnnotationDocument> document;
  };
  void prune() const;

  mutable std::map<std::string, Entry> documents_;
  std::shared_ptr<Listeners> listeners_;  // documents' observers hold it weakly
};

}  // namespace lps
