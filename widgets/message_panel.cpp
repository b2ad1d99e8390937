#include "message_panel.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace lb {

MessagePanel::MessagePanel(QWidget* parent) : QFrame(parent), text_(new QLabel), close_(new QToolButton) {
  setObjectName(QStringLiteral("messagePanel"));
  setFrameShape(QFrame::StyledPanel);
  setStyleSheet(
      QStringLiteral("#messagePanel { background: #5a1e1e; } #messagePanel QLabel { color: #ffecec; }"));
  auto* icon = new QLabel;
  icon->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(20, 20));
  text_->setObjectName(QStringLiteral("messageText"));
  text_->setWordWrap(true);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* all = new QPushButton(tr("All Messages…"));
  all->setObjectName(QStringLiteral("messageLogButton"));
  close_->setObjectName(QStringLiteral("messageClose"));
  close_->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
  close_->setToolTip(tr("Dismiss"));
  close_->setAutoRaise(true);
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(6, 3, 3, 3);
  h->addWidget(icon);
  h->addWidget(text_, 1);
  h->addWidget(all);
  h->addWidget(close_);
  connect(close_, &QToolButton::clicked, this, &MessagePanel::dismiss);
  connect(all, &QPushButton::clicked, this, [this] { showLog(window()); });
  hide();
}

void MessagePanel::showError(const QString& message) {
  if (message.isEmpty()) return;
  log_ << QStringLiteral("%1  %2").arg(QTime::currentTime().toString(QStringLiteral("hh:mm:ss")), message);
  text_->setText(message);
  show();
  Q_EMIT logChanged();
}

void MessagePanel::dismiss() {
  hide();
}

QString MessagePanel::text() const {
  return isVisible() ? text_->text() : QString();
}

void MessagePanel::showLog(QWidget* parent) {
  QDialog dialog(parent);
  dialog.setObjectName(QStringLiteral("messageLogDialog"));
  dialog.setWindowTitle(tr("Messages"));
  auto* view = new QPlainTextEdit;
  view->setReadOnly(true);
  view->setPlainText(log_.isEmpty() ? tr("No messages in this session.") : log_.join(QLatin1Char('\n')));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* v = new QVBoxLayout(&dialog);
  v->addWidget(view);
  v->addWidget(buttons);
  dialog.resize(640, 360);
  dialog.exec();
}

}  // namespace lb
