#pragma once
// One varied parameter of the Tune dock: the key (from the plugin's schema), and its values as a range
// (lo, hi, step spin boxes initialised from the schema) or a list. text() is the `--vary` argument of
// `lidarbench-cli sweep`, so the dock and the CLI check values the same way (tune::parseVary).
#include <QString>
#include <QWidget>
#include <optional>

#include "lidarbench/plugin/algorithm.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QStackedWidget;

namespace lb {

class TuneVaryRow : public QWidget {
  Q_OBJECT

 public:
  // `optional`: the key box starts with "— none —" (the second parameter).
  explicit TuneVaryRow(bool optional, QWidget* parent = nullptr);

  // Fills the key box from the schema (numeric, bool and choice parameters); `current` seeds lists.
  void setSchema(const ParameterSchema& schema, const ParameterValues& current);
  // Selects `key` and resets its values from the schema; false for an unknown key.
  bool setKey(const QString& key);
  QString key() const;  // "" = none
  bool isRange() const;
  // Range mode (numeric keys only).
  void setRange(double lo, double hi, double step);
  void setList(const QString& values);  // comma-separated; switches to list mode
  // "KEY=LO:HI:STEP" or "KEY=V1,V2,…"; "" when no key is chosen.
  QString text() const;

  QComboBox* keyBox() const { return keyBox_; }
  QComboBox* modeBox() const { return modeBox_; }
  QDoubleSpinBox* loBox() const { return lo_; }
  QDoubleSpinBox* hiBox() const { return hi_; }
  QDoubleSpinBox* stepBox() const { return step_; }
  QLineEdit* listEdit() const { return list_; }

 Q_SIGNALS:
  void changed();

 private:
  void resetValues();
  void updateCount();
  const ParameterSpec* spec() const;

  bool optional_;
  ParameterSchema schema_;
  ParameterValues current_;
  QComboBox* keyBox_;
  QComboBox* modeBox_;
  QStackedWidget* pages_;
  QDoubleSpinBox *lo_, *hi_, *step_;
  QLineEdit* list_;
  QLabel* count_;
};

// The number of values of LO:HI:STEP as the sweep counts them (inclusive, with a small tolerance).
int64_t rangeValueCount(double lo, double hi, double step);

}  // namespace lb
