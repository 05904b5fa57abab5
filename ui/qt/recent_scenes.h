#pragma once
// The File > Open Recent list, kept in QSettings (most recent first, existing files only).

#include <QString>
#include <QStringList>

namespace attache::ui {

class RecentScenes {
 public:
  static constexpr int kMaxEntries = 8;

  /// Entries whose files still exist.
  static QStringList list();
  /// Moves `path` (made absolute) to the front.
  static void add(const QString& path);
  static void remove(const QString& path);
  static void clear();
};

}  // namespace attache::ui
