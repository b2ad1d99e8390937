#include "source_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace lb {

SourcePanel::SourcePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  spec_ = new QLineEdit;
  spec_->setObjectName(QStringLiteral("sourceSpec"));
  spec_->setPlaceholderText(tr("file, folder, capture.pcap, udp://0.0.0.0:2368 or sim:conveyor"));
  spec_->setToolTip(tr("A SOURCE as on the command line; press Enter to open it"));
  auto* open = new QPushButton(tr("Open"));
  row->addWidget(spec_, 1);
  row->addWidget(open);
  layout->addLayout(row);
  connect(open, &QPushButton::clicked, this, [this] { request(spec_->text().trimmed()); });
  connect(spec_, &QLineEdit::returnPressed, this, [this] { request(spec_->text().trimmed()); });

  auto* pickers = new QHBoxLayout;
  auto* files = new QPushButton(tr("Files…"));
  auto* folder = new QPushButton(tr("Folder…"));
  auto* capture = new QPushButton(tr("Capture…"));
  files->setToolTip(tr("Open one or more point cloud files (pcd, ply, las, csv, bin) or a session"));
  folder->setToolTip(tr("Open a dataset root (frames/, labels/, objects/)"));
  capture->setToolTip(tr("Open a Velodyne pcap capture"));
  pickers->addWidget(files);
  pickers->addWidget(folder);
  pickers->addWidget(capture);
  layout->addLayout(pickers);
  connect(files, &QPushButton::clicked, this, &SourcePanel::openFiles);
  connect(folder, &QPushButton::clicked, this, &SourcePanel::openDirectory);
  connect(capture, &QPushButton::clicked, this, &SourcePanel::openCapture);

  auto* sim = new QGroupBox(tr("Simulator"));
  auto* simForm = new QFormLayout(sim);
  simScene_ = new QComboBox;
  simScene_->setEditable(true);
  simScene_->addItems({QStringLiteral("conveyor"), QStringLiteral("powerline"), QStringLiteral("crane_yard"),
                       QStringLiteral("room")});
  simSensor_ = new QComboBox;
  simSensor_->addItem(tr("scene default"), QString());
  for (const char* s : {"vlp16", "vlp16_hires", "hdl32e", "vlp32c", "hokuyo_urg04lx", "mems_40x30"})
    simSensor_->addItem(QString::fromLatin1(s), QString::fromLatin1(s));
  simSeed_ = new QSpinBox;
  simSeed_->setRange(0, 1000000);
  simSeed_->setValue(1);
  auto* simStart = new QPushButton(tr("Start simulation"));
  simForm->addRow(tr("Scene:"), simScene_);
  simForm->addRow(tr("Sensor:"), simSensor_);
  simForm->addRow(tr("Seed:"), simSeed_);
  simForm->addRow(simStart);
  layout->addWidget(sim);
  connect(simStart, &QPushButton::clicked, this, [this] { request(simulatorSpec()); });

  auto* live = new QGroupBox(tr("Live Velodyne (UDP)"));
  auto* liveForm = new QFormLayout(live);
  liveAddress_ = new QLineEdit(QStringLiteral("0.0.0.0"));
  liveAddress_->setToolTip(tr("Local address to bind (0.0.0.0 = every interface)"));
  livePort_ = new QSpinBox;
  livePort_->setRange(1, 65535);
  livePort_->setValue(2368);
  liveModel_ = new QComboBox;
  liveModel_->addItem(tr("from the packets"), QString());
  for (const char* m : {"vlp16", "vlp16_hires", "hdl32e", "vlp32c"})
    liveModel_->addItem(QString::fromLatin1(m), QString::fromLatin1(m));
  auto* connectLive = new QPushButton(tr("Connect"));
  liveForm->addRow(tr("Address:"), liveAddress_);
  liveForm->addRow(tr("Port:"), livePort_);
  liveForm->addRow(tr("Model:"), liveModel_);
  liveForm->addRow(connectLive);
  layout->addWidget(live);
  connect(connectLive, &QPushButton::clicked, this, [this] {
    SourceOptions o;
    o.model = liveModel().toStdString();
    request(liveSpec(), o);
  });

  auto* recentBox = new QGroupBox(tr("Recent"));
  auto* recentLayout = new QVBoxLayout(recentBox);
  recentList_ = new QListWidget;
  recentList_->setObjectName(QStringLiteral("recentList"));
  recentLayout->addWidget(recentList_);
  layout->addWidget(recentBox, 1);
  connect(recentList_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { request(item->text()); });
}

void SourcePanel::setCurrent(const QString& spec) {
  spec_->setText(spec);
  recent_.removeAll(spec);
  recent_.prepend(spec);
  while (recent_.size() > 12) recent_.removeLast();
  setRecent(recent_);
}

void SourcePanel::setRecent(const QStringList& recent) {
  recent_ = recent;
  recentList_->clear();
  recentList_->addItems(recent_);
}

QString SourcePanel::simulatorSpec() const {
  QString spec = QStringLiteral("sim:") + simScene_->currentText().trimmed();
  QStringList query;
  const QString sensor = simSensor_->currentData().toString();
  if (!sensor.isEmpty()) query << QStringLiteral("sensor=") + sensor;
  if (simSeed_->value() != 1) query << QStringLiteral("seed=%1").arg(simSeed_->value());
  if (!query.isEmpty()) spec += QLatin1Char('?') + query.join(QLatin1Char('&'));
  return spec;
}

QString SourcePanel::liveSpec() const {
  return QStringLiteral("udp://%1:%2").arg(liveAddress_->text().trimmed()).arg(livePort_->value());
}

QString SourcePanel::liveModel() const {
  return liveModel_->currentData().toString();
}

void SourcePanel::openFiles() {
  const QStringList files =
      QFileDialog::getOpenFileNames(this, tr("Open point clouds"), QString(),
                                    tr("Point clouds and sessions (*.pcd *.ply *.las *.csv *.xyz *.txt *.bin "
                                       "*.pcap *.h5 *.db3 *.mcap *.yaml *.yml);;All files (*)"));
  if (files.isEmpty()) return;
  // Several files are opened as the first one (a folder of frames is a dataset root).
  request(files.first());
}

void SourcePanel::openDirectory() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a dataset root"));
  if (!dir.isEmpty()) request(dir);
}

void SourcePanel::openCapture() {
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open a Velodyne capture"), QString(),
                                   tr("Captures and ROS 2 bags (*.pcap *.pcapng *.db3 *.mcap);;All "
                                      "files (*)"));
  if (!file.isEmpty()) request(file);
}

void SourcePanel::request(const QString& spec, const SourceOptions& options) {
  if (spec.isEmpty()) return;
  Q_EMIT sourceRequested(spec, options);
}

}  // namespace lb
