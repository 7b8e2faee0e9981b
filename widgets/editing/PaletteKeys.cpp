#include "widgets/editing/PaletteKeys.h"

namespace lps {

QList<QKeySequence> withUsSymbol(const QKeySequence& key) {
  static const int symbols[10] = {Qt::Key_ParenRight,  Qt::Key_Exclam,    Qt::Key_At,
                                  Qt::Key_NumberSign,  Qt::Key_Dollar,    Qt::Key_Percent,
                                  Qt::Key_AsciiCircum, Qt::Key_Ampersand, Qt::Key_Asterisk,
                                  Qt::Key_ParenLeft};
  QList<QKeySequence> keys{key};
  const int combined = key[0];
  const int code = combined & ~Qt::KeyboardModifierMask;
  if (code >= Qt::Key_0 && code <= Qt::Key_9) {
    keys << QKeySequence((combined & Qt::KeyboardModifierMask) + symbols[code - Qt::Key_0]);
  }
  return keys;
}

}  // namespace lps
