#pragma once
// Errors that must not vanish: a non-blocking bar above the view naming the file and the reason, which
// stays until dismissed (or replaced by the next message), and a log of every message of the session
// (Help > Messages…).
#include <QDateTime>
#include <QFrame>
#include <QStringList>

class QLabel;
class QToolButton;

namespace lb {

class MessagePanel : public QFrame {
  Q_OBJECT

 public:
  explicit MessagePanel(QWidget* parent = nullptr);

  void showError(const QString& message);
  void dismiss();
  QString text() const;
  // Every message shown, oldest first, as "hh:mm:ss  message".
  const QStringList& log() const { return log_; }
  // The log in a dialog (Help > Messages…).
  void showLog(QWidget* parent);

 Q_SIGNALS:
  void logChanged();

 private:
  QLabel* text_;
  QToolButton* close_;
  QStringList log_;
};

}  // namespace lb
