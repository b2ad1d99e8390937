#include "lidarbench/frame_source.h"

#include <QCoreApplication>
#include <filesystem>

#include "lidarbench/dataset.h"
#include "lidarbench/error.h"
#include "lidarbench/io/bag.h"
#include "lidarbench/io/formats.h"
#include "lidarbench/io/hdf5.h"
#include "lidarbench/util/text.h"
#include "model/source_backends.h"

namespace lb {

FrameSource::Status FrameSource::nextFrame(Frame& out, std::chrono::milliseconds) {
  const auto count = frameCount();
  if (count && streamCursor_ >= *count) return Status::End;
  out = readFrame(streamCursor_++);
  return Status::Frame;
}

std::unique_ptr<FrameSource> openSource(const std::string& spec, const SourceOptions& options) {
  if (spec.empty()) {
    throw UsageError(QCoreApplication::translate("lb::Source", "no SOURCE given").toStdString());
  }
  if (startsWith(spec, "sim:")) return detail::openSimSource(spec, options);
  if (startsWith(spec, "udp://")) return detail::openUdpSource(spec, options);
  if (startsWith(spec, "bag:")) return detail::openBagSource(spec, options);
  std::error_code ec;
  if (!std::filesystem::exists(spec, ec)) {
    throw Error(QCoreApplication::translate("lb::Source", "%1: no such file or directory")
                    .arg(QString::fromStdString(spec))
                    .toStdString());
  }
  if (isBagSource(spec)) return detail::openBagSource(spec, options);  // bag folder, .db3 or .mcap
  if (std::filesystem::is_directory(spec, ec)) {
    if (!isDatasetRoot(spec)) {
      throw Error(QCoreApplication::translate(
                      "lb::Source", "%1: a directory SOURCE must be a dataset root (frames/ or classes.yaml)")
                      .arg(QString::fromStdString(spec))
                      .toStdString());
    }
    return std::make_unique<DatasetSource>(spec, options);
  }
  if (detectFormat(spec) == FileFormat::Pcap) return detail::openPcapSource(spec, options);
  if (detectFormat(spec) == FileFormat::Hdf5) return std::make_unique<Hdf5Source>(spec, options);
  return detail::openFileSource(spec, options);
}

}  // namespace lb
