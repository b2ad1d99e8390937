#pragma once
// The Tune dock (threshold tuning in the workbench): pick one or two parameters of the plugin on the
// Algorithm panel, their ranges or lists, the objective and the frames (the frame on screen, the frames of
// the source, or the frames the labeling session has scored); run the sweep (tune::SweepRunner) in the
// background with progress and Cancel, and watch the curve (one parameter) or heat map (two) fill in.
// Clicking a point, a cell or a results row applies that combination to the Algorithm panel as one undo
// step (tune_apply_command.h); "Save as Preset…" writes the best or the selected combination as a preset.
// Keys: Enter runs, Esc cancels, Ctrl+Z / Ctrl+Shift+Z undo and redo an apply (while the dock has focus).
#include <QElapsedTimer>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>

#include "tune/tune_results.h"

class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QSplitter;
class QTableWidget;
class QTimer;
class QToolButton;
class QUndoStack;

namespace lb {

class MainWindow;
class TuneJob;
class TunePlotView;
class TuneVaryRow;
struct TuneFrameRequest;

class TunePanel : public QWidget {
  Q_OBJECT

 public:
  enum class FrameChoice { OnScreen = 0, Source = 1, Labeled = 2 };
  enum class Metric { PointsF1 = 0, PointsIou = 1, ObjectsAccuracy = 2, ObjectsF1 = 3 };

  explicit TunePanel(MainWindow* window, QWidget* parent = nullptr);
  ~TunePanel() override;

  // Starts the sweep from the controls; false (message in lastError()) for a bad spec or no plugin.
  bool startSweep();
  void cancelSweep();
  bool running() const;
  // Applies a finished combination to the Algorithm panel (one undo step); false + message when it
  // cannot (another plugin on the panel, unknown combination).
  bool applyCombination(int64_t combination);
  // Writes the selected combination (else the best) as a preset; false + message on failure.
  bool savePresetTo(const QString& path);

  TuneVaryRow* varyRow(int i) const { return vary_[i]; }
  QComboBox* metricBox() const { return metric_; }
  QComboBox* classBox() const { return class_; }
  QComboBox* framesBox() const { return frames_; }
  QSpinBox* frameLimitBox() const { return frameLimit_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QTableWidget* table() const { return table_; }
  TunePlotView* plot() const { return plot_; }
  QUndoStack* undoStack() const { return undo_; }
  const TuneResults& results() const { return results_; }
  QString lastError() const { return error_; }
  QString statusText() const;
  // Side by side (a top or bottom dock) or stacked (left or right).
  void setWide(bool wide);

 public Q_SLOTS:
  // Shows the dock with `key` as the (first) varied parameter, its range reset from the schema.
  void tuneParameter(const QString& key);
  // Follows the plugin on the Algorithm panel (new keys; the undo history of another plugin is dropped).
  void refreshPlugin();

 Q_SIGNALS:
  void sweepFinished();
  void sweepCanceled();
  void sweepFailed(const QString& message);
  void rowAdded(qint64 combination);
  void applied(const lb::ParameterValues& values);

 protected:
  bool event(QEvent* event) override;  // Ctrl+Z / Ctrl+Shift+Z while the dock has focus
  void keyPressEvent(QKeyEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  QWidget* buildControls();
  QWidget* buildResults();
  void fillObjectiveDefaults(const PluginInfo& info);
  std::optional<tune::SweepSpec> specFromControls();
  bool frameRequest(TuneFrameRequest& request);
  void onRows(const std::vector<tune::SweepRow>& rows, qint64 done, qint64 total);
  void onFinished();
  void onStopped(const QString& message, bool failed);
  void setRunning(bool on);
  void insertTableRow(size_t position, const tune::SweepRow& row);
  void markBest();
  void redraw();
  void fail(const QString& message);
  void note(const QString& message);
  QDockWidget* dock() const;

  MainWindow* window_;
  TuneVaryRow* vary_[2] = {nullptr, nullptr};
  QComboBox *metric_ = nullptr, *class_ = nullptr, *frames_ = nullptr, *search_ = nullptr;
  QSpinBox* frameLimit_ = nullptr;
  QDoubleSpinBox* maxMs_ = nullptr;
  QLineEdit* roi_ = nullptr;
  QPushButton *run_ = nullptr, *cancel_ = nullptr, *savePreset_ = nullptr;
  QToolButton *undoButton_ = nullptr, *redoButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  TunePlotView* plot_ = nullptr;
  QTableWidget* table_ = nullptr;
  QUndoStack* undo_ = nullptr;
  QTimer* redrawTimer_ = nullptr;
  QSplitter* splitter_ = nullptr;
  QTimer* pluginTimer_ = nullptr;
  std::unique_ptr<TuneJob> job_;
  TuneResults results_;
  QString plugin_;       // the plugin the keys are listed for
  QString sweepPlugin_;  // the plugin of the results shown
  ParameterValues sweepBase_;
  QString objectiveText_;
  std::optional<int64_t> markedBest_;  // the row shown in bold
  QString error_;
  QElapsedTimer clock_;
};

// Adds the Tune dock to the window (View > Panels, Algorithm > Tune…, Edit > undo/redo of applies).
TunePanel* installTuneDock(MainWindow* window);

}  // namespace lb
