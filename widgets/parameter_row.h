#pragma once
// One parameter of the Algorithm panel, generated from its schema entry: the label (with the unit and a
// marker when the value differs from the default) over the editor; numbers get a slider under them.
// Precision comes from the schema: the spin box steps by `step`, arrow keys and the wheel on the
// slider move one step, Page Up/Down a tenth of the range, and a `"scale": "log"` parameter's slider
// moves geometrically. A typed value outside the range is refused with a message (never clamped).
// The "⋯" button holds the per-parameter actions (reset to default, Tune…).
#include <QDoubleSpinBox>
#include <QSlider>
#include <QWidget>

#include "lidarbench/plugin/parameters.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QMenu;
class QToolButton;

namespace lb {

// Arrow keys and the wheel ask for fine steps (fineStep) instead of moving the slider themselves.
class FineSlider : public QSlider {
  Q_OBJECT

 public:
  explicit FineSlider(QWidget* parent = nullptr) : QSlider(Qt::Horizontal, parent) {}

 Q_SIGNALS:
  void fineStep(int steps);

 protected:
  void keyPressEvent(QKeyEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  int wheelRemainder_ = 0;
};

// Accepts any number while typing; on Enter or focus loss a value outside [min, max] is reported with
// refused() and the previous value stays.
class ParameterSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  using QDoubleSpinBox::QDoubleSpinBox;
  QValidator::State validate(QString& text, int& pos) const override;
  void fixup(QString& text) const override;

 Q_SIGNALS:
  void refused(const QString& typed) const;
};

class ParameterRow : public QWidget {
  Q_OBJECT

 public:
  explicit ParameterRow(const ParameterSpec& spec, QWidget* parent = nullptr);
  const ParameterSpec& spec() const { return spec_; }
  ParameterValue value() const;
  void setValue(const ParameterValue& v);  // no edited() signal
  // Marks the label when the value differs from the schema default.
  void setDiffersFromDefault(bool differs);
  bool differsFromDefault() const { return differs_; }
  // Shows "Tune…" in the actions menu (when something listens to the panel's tuneRequested).
  void setTuneAvailable(bool available);

  FineSlider* slider() const { return slider_; }  // null for bool and choice
  QWidget* editor() const;                        // spin box, check box or combo box
  QLabel* label() const { return label_; }
  QToolButton* actionsButton() const { return actions_; }
  QMenu* actionsMenu() const { return menu_; }
  // Slider position <-> value (linear over the schema's steps, or geometric for a log scale).
  int sliderPosition(double value) const;
  double valueAtSlider(int position) const;

 Q_SIGNALS:
  void edited();
  void refused(const QString& message);
  void resetRequested();
  void tuneRequested();

 private:
  void buildNumeric();
  void setNumber(double v);
  QString toolTipText() const;

  ParameterSpec spec_;
  QLabel* label_ = nullptr;
  FineSlider* slider_ = nullptr;
  ParameterSpinBox* spin_ = nullptr;
  QCheckBox* check_ = nullptr;
  QComboBox* choice_ = nullptr;
  QToolButton* actions_ = nullptr;
  QMenu* menu_ = nullptr;
  QAction* tune_ = nullptr;
  int positions_ = 0;
  bool updating_ = false;
  bool differs_ = false;
};

}  // namespace lb
