#pragma once
// The keys of a palette class as shortcuts: Shift+digit arrives as the digit's symbol on a US
// keyboard, so both spellings are accepted. Shared by the main and the aggregated window.

#include <QKeySequence>
#include <QList>

namespace lps {

QList<QKeySequence> withUsSymbol(const QKeySequence& key);

}  // namespace lps
