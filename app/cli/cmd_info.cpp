// lidarbench-cli info SOURCE
// A bag: its storage and topics (type, message count, time span). Any other source: what opening it says
// (kind, frames, rate, sensor, counters).
#include <QCoreApplication>
#include <iomanip>
#include <iostream>

#include "cli_util.h"
#include "lidarbench/io/bag.h"
#include "lidarbench/util/text.h"

namespace lb::cli {
namespace {

QString trInfo(const char* text) {
  return QCoreApplication::translate("lb::cli", text);
}

std::string seconds(int64_t ns) {
  return formatFixed(ns * 1e-9, 6);
}

void printBag(const BagInfo& info) {
  std::cout << toStd(trInfo("bag: %1 (%2)")
                         .arg(QString::fromStdString(info.path), QString::fromStdString(info.storage)))
            << "\n";
  int64_t first = 0, last = 0, messages = 0;
  bool any = false;
  for (const BagTopicInfo& t : info.topics) {
    if (t.messages > 0) {
      first = any ? std::min(first, t.firstNs) : t.firstNs;
      last = any ? std::max(last, t.lastNs) : t.lastNs;
      any = true;
    }
    messages += t.messages;
  }
  std::cout << toStd(trInfo("messages: %1").arg(messages)) << "\n";
  if (any)
    std::cout << toStd(trInfo("time: %1 .. %2 s (%3 s)")
                           .arg(QString::fromStdString(seconds(first)), QString::fromStdString(seconds(last)),
                                QString::fromStdString(formatFixed((last - first) * 1e-9, 6))))
              << "\n";
  std::cout << toStd(trInfo("topics: %1").arg(info.topics.size())) << "\n";
  for (const BagTopicInfo& t : info.topics) {
    std::cout << "  " << t.name << "  " << t.type << "  " << toStd(trInfo("%1 messages").arg(t.messages));
    if (t.messages > 0) std::cout << "  " << seconds(t.firstNs) << " .. " << seconds(t.lastNs);
    if (!t.supported) std::cout << "  " << toStd(trInfo("(not readable)"));
    std::cout << "\n";
  }
}

std::string kindName(FrameSource::Kind kind) {
  switch (kind) {
    case FrameSource::Kind::Recording:
      return "recording";
    case FrameSource::Kind::Generated:
      return "generated";
    case FrameSource::Kind::Live:
      return "live";
  }
  return "recording";
}

}  // namespace

int runInfo(const QStringList& args) {
  QCommandLineParser parser;
  addDecoderOptions(parser);
  if (!parseCommand(parser, args, specOf("info"), 1, 1)) return 0;
  const std::string spec = toStd(parser.positionalArguments()[0]);
  if (isBagSource(spec)) {
    printBag(describeBag(spec));
    return 0;
  }
  auto source = openSource(spec, sourceOptions(parser));
  std::cout << toStd(trInfo("source: %1").arg(QString::fromStdString(source->name()))) << "\n";
  std::cout << toStd(trInfo("kind: %1").arg(QString::fromStdString(kindName(source->kind())))) << "\n";
  if (const auto n = source->frameCount()) std::cout << toStd(trInfo("frames: %1").arg(*n)) << "\n";
  if (source->nominalRate() > 0)
    std::cout << toStd(
                     trInfo("rate: %1 Hz").arg(QString::fromStdString(formatFixed(source->nominalRate(), 3))))
              << "\n";
  if (const auto sensor = source->sensor(); sensor && !sensor->model.empty())
    std::cout << toStd(trInfo("sensor: %1").arg(QString::fromStdString(sensor->model))) << "\n";
  for (const auto& [name, value] : source->counters()) std::cout << "  " << name << ": " << value << "\n";
  return 0;
}

}  // namespace lb::cli
