#pragma once
// "Apply tuned parameters": a swept combination set on the Algorithm panel as one undo step. It lives on
// the Tune dock's own QUndoStack, not in the labeling QUndoGroup: that group's active stack follows the
// frame on screen, and a parameter change is not an edit of any frame's labels (undoing a label stroke
// must never move a threshold, and stepping to another frame must not hide the parameter history).
#include <QPointer>
#include <QString>
#include <QUndoCommand>

#include "lidarbench/plugin/parameters.h"

namespace lb {

class AlgorithmPanel;

class ApplyTunedParameters : public QUndoCommand {
 public:
  // `before` and `after` hold the same keys (the varied ones) of plugin `pluginId`.
  ApplyTunedParameters(AlgorithmPanel* panel, QString pluginId, ParameterValues before,
                       ParameterValues after);
  void undo() override;
  void redo() override;

 private:
  void apply(const ParameterValues& values);
  QPointer<AlgorithmPanel> panel_;
  QString pluginId_;
  ParameterValues before_, after_;
};

// "b_i = 6, d_th = 0.4" (for the undo text and the status line).
QString describeParameters(const ParameterValues& values);

}  // namespace lb
