#include "file_drop.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QUrl>
#include <QWidget>

#include "lidarbench/io/bag.h"
#include "lidarbench/io/formats.h"
#include "session.h"

namespace lb {

FileDropHandler::FileDropHandler(QWidget* window, OpenFn open, ReportFn report)
    : QObject(window), window_(window), open_(std::move(open)), report_(std::move(report)) {
  window_->setAcceptDrops(true);
  window_->installEventFilter(this);
}

QStringList FileDropHandler::localPaths(const QMimeData* mime) {
  QStringList paths;
  if (!mime || !mime->hasUrls()) return paths;
  for (const QUrl& url : mime->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  return paths;
}

std::optional<QString> FileDropHandler::refusalReason(const QString& path) {
  const QFileInfo info(path);
  if (!info.exists()) return tr("%1: no such file or directory").arg(path);
  if (info.isDir()) return std::nullopt;  // openSource says whether it is a dataset root
  const std::string p = path.toStdString();
  if (isSessionFile(p) || detectFormat(p) != FileFormat::Unknown || isBagSource(p)) return std::nullopt;
  return tr("%1: not a file LidarBench can open (point clouds: pcd, ply, las, csv/xyz/txt, KITTI bin; "
            "captures: pcap; ROS 2 bags: db3, mcap or their folder; dataset folders; session files)")
      .arg(path);
}

void FileDropHandler::refuse(const QString& message) {
  report_(message);
  // open(), not exec(): the drop returns at once and the stream keeps running behind the box.
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open the dropped item"), message,
                              QMessageBox::Ok, window_);
  box->setObjectName(QStringLiteral("dropErrorBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

bool FileDropHandler::openPaths(const QStringList& paths) {
  if (paths.isEmpty()) {
    refuse(tr("Only local files and folders can be dropped here"));
    return false;
  }
  const QString& path = paths.first();
  if (const auto reason = refusalReason(path)) {
    refuse(*reason);
    return false;
  }
  const QString error = open_(path);
  if (!error.isEmpty()) {
    refuse(error);
    return false;
  }
  if (paths.size() > 1)
    report_(tr("%n more dropped item(s) ignored: one source is open at a time", nullptr,
               static_cast<int>(paths.size() - 1)));
  return true;
}

bool FileDropHandler::eventFilter(QObject* watched, QEvent* event) {
  if (watched != window_) return false;
  switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove: {
      auto* e = static_cast<QDropEvent*>(event);
      // Accept any local file so the drop happens and an unsupported one gets its message.
      if (!localPaths(e->mimeData()).isEmpty()) e->acceptProposedAction();
      return true;
    }
    case QEvent::Drop: {
      auto* e = static_cast<QDropEvent*>(event);
      const QStringList paths = localPaths(e->mimeData());
      e->acceptProposedAction();
      openPaths(paths);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace lb
