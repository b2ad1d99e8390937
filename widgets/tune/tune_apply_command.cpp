#include "tune/tune_apply_command.h"

#include <QCoreApplication>
#include <QStringList>

#include "algorithm_panel.h"
#include "lidarbench/error.h"

namespace lb {

QString describeParameters(const ParameterValues& values) {
  QStringList parts;
  for (const auto& [key, value] : values.all())
    parts << QStringLiteral("%1 = %2").arg(QString::fromStdString(key),
                                           QString::fromStdString(valueToString(value)));
  return parts.join(QStringLiteral(", "));
}

ApplyTunedParameters::ApplyTunedParameters(AlgorithmPanel* panel, QString pluginId, ParameterValues before,
                                           ParameterValues after)
    : panel_(panel), pluginId_(std::move(pluginId)), before_(std::move(before)), after_(std::move(after)) {
  setText(QCoreApplication::translate("lb::TunePanel", "Apply tuned parameters (%1)")
              .arg(describeParameters(after_)));
}

void ApplyTunedParameters::undo() {
  apply(before_);
}

void ApplyTunedParameters::redo() {
  apply(after_);
}

void ApplyTunedParameters::apply(const ParameterValues& values) {
  // Another plugin on the panel since: the step no longer means anything; the stack drops it.
  if (!panel_ || panel_->pluginId() != pluginId_) {
    setObsolete(true);
    return;
  }
  try {
    panel_->setValues(values);
  } catch (const Error&) {
    setObsolete(true);  // the values were validated when applied; a changed schema makes them stale
  }
}

}  // namespace lb
