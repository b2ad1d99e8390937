#include "object_panel.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace lb {

ObjectPanel::ObjectPanel(QWidget* parent) : QWidget(parent), tree_(new QTreeWidget) {
  tree_->setObjectName(QStringLiteral("objectTree"));
  tree_->setColumnCount(3);
  tree_->setHeaderLabels({tr("Id"), tr("Class"), tr("Centroid (m)")});
  tree_->setRootIsDecorated(false);
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* grid = new QGridLayout;
  const QString rows[3] = {tr("Centroid"), tr("Box min"), tr("Box max")};
  for (int r = 0; r < 3; ++r) {
    grid->addWidget(new QLabel(rows[r]), r, 0);
    for (int c = 0; c < 3; ++c) {
      auto* s = new QDoubleSpinBox;
      s->setRange(-1e6, 1e6);
      s->setDecimals(3);
      s->setSingleStep(0.05);
      s->setSuffix(tr(" m"));
      s->setKeyboardTracking(false);
      s->setEnabled(false);
      const int which = 3 * r + c;
      spins_[static_cast<size_t>(which)] = s;
      grid->addWidget(s, r, c + 1);
      connect(s, &QDoubleSpinBox::valueChanged, this, [this, which] { onEdited(which); });
    }
  }
  delete_ = new QPushButton(tr("Delete Object"));
  delete_->setEnabled(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tree_, 1);
  layout->addLayout(grid);
  layout->addWidget(delete_);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this] {
    showSelected();
    const auto id = selectedObject();
    Q_EMIT selectionChanged(id ? static_cast<qint64>(*id) : -1);
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (const auto id = selectedObject()) Q_EMIT deleteRequested(*id);
  });
}

void ObjectPanel::setObjects(const std::vector<Object>& objects, const ClassTable& classes) {
  const std::optional<uint32_t> selected = selectedObject();
  objects_ = objects;
  updating_ = true;
  tree_->clear();
  for (const Object& o : objects) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setText(0, QString::number(o.id));
    item->setText(1, QString::fromStdString(classes.nameOf(o.classId)));
    item->setText(2, QStringLiteral("%1, %2, %3")
                         .arg(o.centroid[0], 0, 'f', 2)
                         .arg(o.centroid[1], 0, 'f', 2)
                         .arg(o.centroid[2], 0, 'f', 2));
    item->setData(0, Qt::UserRole, o.id);
    if (selected && *selected == o.id) tree_->setCurrentItem(item);
  }
  updating_ = false;
  showSelected();
}

std::optional<uint32_t> ObjectPanel::selectedObject() const {
  const QTreeWidgetItem* item = tree_->currentItem();
  if (!item) return std::nullopt;
  return item->data(0, Qt::UserRole).toUInt();
}

void ObjectPanel::selectObject(uint32_t id) {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->data(0, Qt::UserRole).toUInt() == id)
      tree_->setCurrentItem(tree_->topLevelItem(i));
}

void ObjectPanel::showSelected() {
  const auto id = selectedObject();
  const Object* o = nullptr;
  for (const Object& c : objects_)
    if (id && c.id == *id) o = &c;
  updating_ = true;
  for (size_t k = 0; k < 9; ++k) {
    spins_[k]->setEnabled(o != nullptr);
    if (o) {
      const Vec3d& v = k < 3 ? o->centroid : k < 6 ? o->min : o->max;
      spins_[k]->setValue(v[k % 3]);
    }
  }
  delete_->setEnabled(o != nullptr);
  updating_ = false;
}

void ObjectPanel::onEdited(int which) {
  if (updating_) return;
  const auto id = selectedObject();
  if (!id) return;
  const Object* o = nullptr;
  for (const Object& c : objects_)
    if (c.id == *id) o = &c;
  if (!o) return;
  const auto value = [this](int k) { return spins_[static_cast<size_t>(k)]->value(); };
  if (which < 3) {
    Q_EMIT moveRequested(
        *id, Vec3d{value(0) - o->centroid[0], value(1) - o->centroid[1], value(2) - o->centroid[2]});
    return;
  }
  Vec3d min{value(3), value(4), value(5)}, max{value(6), value(7), value(8)};
  for (int a = 0; a < 3; ++a)
    if (min[static_cast<size_t>(a)] > max[static_cast<size_t>(a)]) return;  // wait for a valid box
  Q_EMIT resizeRequested(*id, min, max);
}

}  // namespace lb
