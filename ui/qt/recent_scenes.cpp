#include "ui/qt/recent_scenes.h"

#include <QFileInfo>
#include <QSettings>

namespace attache::ui {

namespace {
const char* const kKey = "recentScenes";

void store(const QStringList& entries) {
  QSettings().setValue(kKey, entries);
}
}  // namespace

QStringList RecentScenes::list() {
  QStringList out;
  for (const QString& p : QSettings().value(kKey).toStringList())
    if (QFileInfo::exists(p) && !out.contains(p)) out << p;
  return out;
}

void RecentScenes::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList entries = list();
  entries.removeAll(absolute);
  entries.prepend(absolute);
  while (entries.size() > kMaxEntries) entries.removeLast();
  store(entries);
}

void RecentScenes::remove(const QString& path) {
  QStringList entries = list();
  entries.removeAll(QFileInfo(path).absoluteFilePath());
  store(entries);
}

void RecentScenes::clear() {
  store({});
}

}  // namespace attache::ui
