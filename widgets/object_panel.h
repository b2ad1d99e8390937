#pragma once
// The labeled objects of the frame on screen: a list (id, class, centroid), and for the selected object
// its centroid (editing it moves the object and its box) and box corners (resize), plus Delete. The panel
// only asks; the label controller turns each request into an undoable core edit.
#include <QWidget>
#include <array>
#include <optional>

#include "lidarbench/class_table.h"
#include "lidarbench/labels.h"

class QDoubleSpinBox;
class QPushButton;
class QTreeWidget;

namespace lb {

class ObjectPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ObjectPanel(QWidget* parent = nullptr);

  void setObjects(const std::vector<Object>& objects, const ClassTable& classes);
  std::optional<uint32_t> selectedObject() const;
  void selectObject(uint32_t id);
  QTreeWidget* tree() const { return tree_; }
  // The editors, in order centroid x, y, z, min x, y, z, max x, y, z.
  const std::array<QDoubleSpinBox*, 9>& editors() const { return spins_; }

 Q_SIGNALS:
  void moveRequested(uint32_t id, const lb::Vec3d& delta);
  void resizeRequested(uint32_t id, const lb::Vec3d& min, const lb::Vec3d& max);
  void deleteRequested(uint32_t id);
  void selectionChanged(qint64 id);  // -1 = none

 private:
  void showSelected();
  void onEdited(int which);
  QTreeWidget* tree_;
  std::array<QDoubleSpinBox*, 9> spins_{};
  QPushButton* delete_;
  std::vector<Object> objects_;
  bool updating_ = false;
};

}  // namespace lb
