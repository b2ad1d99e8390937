#include <QCoreApplication>

#include "bag/bag_reader.h"
#include "lidarbench/error.h"

namespace lb::bag {
std::unique_ptr<BagReader> openMcapBag(const std::vector<std::string>&, const std::string& name) {
  throw Error(QCoreApplication::translate("lb::Bag", "%1: MCAP bags are not supported yet")
                  .arg(QString::fromStdString(name))
                  .toStdString());
}
}  // namespace lb::bag
