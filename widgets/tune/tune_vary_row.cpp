#include "tune/tune_vary_row.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStackedWidget>
#include <algorithm>
#include <cmath>

namespace lb {

namespace {
constexpr int64_t kDefaultValues = 10;  // a fresh range spans the schema's range in about this many steps
constexpr int64_t kMaxDefaultValues = 21;

bool numeric(const ParameterSpec& s) {
  return s.type == ParameterSpec::Type::Double || s.type == ParameterSpec::Type::Int;
}
int decimalsFor(const ParameterSpec& s) {
  if (s.type == ParameterSpec::Type::Int) return 0;
  if (s.step > 0) return std::clamp(static_cast<int>(std::ceil(-std::log10(s.step) + 1e-9)), 0, 6);
  return 3;
}
QString number(double v) {
  return QString::number(v, 'g', 15);
}
}  // namespace

int64_t rangeValueCount(double lo, double hi, double step) {
  if (step <= 0 || hi < lo) return 0;
  return static_cast<int64_t>(std::floor((hi - lo) / step + 1e-9)) + 1;
}

TuneVaryRow::TuneVaryRow(bool optional, QWidget* parent)
    : QWidget(parent),
      optional_(optional),
      keyBox_(new QComboBox),
      modeBox_(new QComboBox),
      pages_(new QStackedWidget),
      lo_(new QDoubleSpinBox),
      hi_(new QDoubleSpinBox),
      step_(new QDoubleSpinBox),
      list_(new QLineEdit),
      count_(new QLabel) {
  keyBox_->setObjectName(QStringLiteral("tuneKey"));
  keyBox_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  keyBox_->setMinimumContentsLength(24);
  modeBox_->setObjectName(QStringLiteral("tuneMode"));
  modeBox_->addItem(tr("Range"));
  modeBox_->addItem(tr("List"));
  modeBox_->setToolTip(tr("A range from low to high (inclusive) in steps, or a list of values"));
  lo_->setObjectName(QStringLiteral("tuneLo"));
  hi_->setObjectName(QStringLiteral("tuneHi"));
  step_->setObjectName(QStringLiteral("tuneStep"));
  lo_->setToolTip(tr("Lowest value"));
  hi_->setToolTip(tr("Highest value (included when the steps reach it)"));
  step_->setToolTip(tr("Step between values"));
  list_->setObjectName(QStringLiteral("tuneList"));
  list_->setPlaceholderText(tr("values, comma-separated"));
  count_->setObjectName(QStringLiteral("tuneCount"));

  auto* range = new QWidget;
  auto* r = new QHBoxLayout(range);
  r->setContentsMargins(0, 0, 0, 0);
  r->addWidget(lo_);
  r->addWidget(new QLabel(tr("to")));
  r->addWidget(hi_);
  r->addWidget(new QLabel(tr("step")));
  r->addWidget(step_);
  pages_->addWidget(range);
  pages_->addWidget(list_);

  // The key on its own line (parameter labels are long), its values under it.
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(keyBox_, 0, 0);
  layout->addWidget(modeBox_, 0, 1);
  layout->addWidget(count_, 0, 2);
  layout->addWidget(pages_, 1, 0, 1, 3);
  layout->setColumnStretch(0, 1);

  connect(keyBox_, &QComboBox::currentIndexChanged, this, [this] {
    resetValues();
    Q_EMIT changed();
  });
  connect(modeBox_, &QComboBox::currentIndexChanged, this, [this](int mode) {
    pages_->setCurrentIndex(mode);
    updateCount();
    Q_EMIT changed();
  });
  for (QDoubleSpinBox* box : {lo_, hi_, step_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
      updateCount();
      Q_EMIT changed();
    });
  connect(list_, &QLineEdit::textChanged, this, [this] {
    updateCount();
    Q_EMIT changed();
  });
  resetValues();
}

void TuneVaryRow::setSchema(const ParameterSchema& schema, const ParameterValues& current) {
  const QString keep = key();
  schema_ = schema;
  current_ = current;
  const QSignalBlocker block(keyBox_);
  keyBox_->clear();
  if (optional_) keyBox_->addItem(tr("— none —"), QString());
  for (const ParameterSpec& s : schema_.specs()) {
    const QString label = QCoreApplication::translate("lb::Parameter", s.label.c_str());
    keyBox_->addItem(QStringLiteral("%1 (%2)").arg(label, QString::fromStdString(s.key)),
                     QString::fromStdString(s.key));
  }
  const int index = keyBox_->findData(keep);
  keyBox_->setCurrentIndex(std::max(index, 0));
  resetValues();
}

bool TuneVaryRow::setKey(const QString& key) {
  const int index = keyBox_->findData(key);
  if (index < 0) return false;
  if (index == keyBox_->currentIndex())
    resetValues();
  else
    keyBox_->setCurrentIndex(index);  // resets the values
  return true;
}

QString TuneVaryRow::key() const {
  return keyBox_->currentData().toString();
}

const ParameterSpec* TuneVaryRow::spec() const {
  const QString k = key();
  return k.isEmpty() ? nullptr : schema_.find(k.toStdString());
}

bool TuneVaryRow::isRange() const {
  return modeBox_->currentIndex() == 0;
}

void TuneVaryRow::setRange(double lo, double hi, double step) {
  modeBox_->setCurrentIndex(0);
  lo_->setValue(lo);
  hi_->setValue(hi);
  step_->setValue(step);
}

void TuneVaryRow::setList(const QString& values) {
  modeBox_->setCurrentIndex(1);
  list_->setText(values);
}

void TuneVaryRow::resetValues() {
  const ParameterSpec* s = spec();
  const bool isNumeric = s && numeric(*s);
  modeBox_->setEnabled(isNumeric);
  pages_->setEnabled(s != nullptr);
  if (!s) {
    updateCount();
    return;
  }
  if (!isNumeric) {
    // Bool and choice parameters: every value, as a list.
    QStringList all;
    if (s->type == ParameterSpec::Type::Bool)
      all = {QStringLiteral("false"), QStringLiteral("true")};
    else
      for (const std::string& c : s->choices) all << QString::fromStdString(c);
    modeBox_->setCurrentIndex(1);
    list_->setText(all.join(QLatin1Char(',')));
    updateCount();
    return;
  }
  const int decimals = decimalsFor(*s);
  const double unit = std::pow(10.0, -decimals);
  // The schema's step when it gives a short range, else about ten steps in multiples of it.
  double step = s->step > 0 ? s->step : unit;
  if (rangeValueCount(s->min, s->max, step) > kMaxDefaultValues)
    step = std::max(step, std::ceil((s->max - s->min) / kDefaultValues / step - 1e-9) * step);
  for (QDoubleSpinBox* box : {lo_, hi_, step_}) {
    const QSignalBlocker block(box);
    box->setDecimals(decimals);
    box->setSingleStep(s->step > 0 ? s->step : unit);
    box->setSuffix(s->unit.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(s->unit));
  }
  {
    const QSignalBlocker b1(lo_), b2(hi_), b3(step_);
    lo_->setRange(s->min, s->max);
    hi_->setRange(s->min, s->max);
    step_->setRange(unit, std::max(unit, s->max - s->min));
    lo_->setValue(s->min);
    hi_->setValue(s->max);
    step_->setValue(step);
  }
  const QSignalBlocker block(list_);
  list_->setText(current_.contains(s->key) ? QString::fromStdString(valueToString(current_.get(s->key)))
                                           : QString());
  modeBox_->setCurrentIndex(0);
  updateCount();
}

void TuneVaryRow::updateCount() {
  int64_t n = 0;
  if (spec()) {
    if (isRange())
      n = rangeValueCount(lo_->value(), hi_->value(), step_->value());
    else
      n = list_->text().trimmed().isEmpty() ? 0 : list_->text().split(QLatin1Char(',')).size();
  }
  count_->setText(spec() ? tr("%n value(s)", nullptr, static_cast<int>(n)) : QString());
}

QString TuneVaryRow::text() const {
  const ParameterSpec* s = spec();
  if (!s) return {};
  const QString k = QString::fromStdString(s->key);
  if (isRange())
    return QStringLiteral("%1=%2:%3:%4")
        .arg(k, number(lo_->value()), number(hi_->value()), number(step_->value()));
  return QStringLiteral("%1=%2").arg(k, list_->text().simplified().remove(QLatin1Char(' ')));
}

}  // namespace lb
