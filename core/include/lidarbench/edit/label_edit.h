#pragma once
// Label edits that apply and revert themselves (issue 6: undo/redo for every label edit). The GUI wraps each
// edit in a QUndoCommand (redo = apply, undo = revert, id() = mergeKey(), mergeWith = mergeWith); the CLI and
// the tests use EditHistory. Nothing here depends on Qt Gui.
//
// Protocol: an edit is applied, reverted and re-applied to the same document state sequence (the undo stack
// guarantees it). Its first apply() records what it changed (only the points whose value changes), so undo
// and redo cost O(changed points), and an edit that changed nothing reports isNoOp().
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lidarbench/frame.h"
#include "lidarbench/labels.h"

namespace lb {

// The labels of one frame being edited: point labels (packed like .label, always one per point) and
// objects. `generation` changes on every apply or revert, so autosave and views can tell what is new.
class LabelDocument {
 public:
  LabelDocument() = default;
  // Pads or checks the point labels against the frame (lb::Error when a non-empty label array has another
  // size).
  LabelDocument(const Frame& frame, FrameLabels labels);

  int64_t frameIndex() const { return frameIndex_; }
  size_t pointCount() const { return pointCount_; }
  const FrameLabels& labels() const { return labels_; }
  uint16_t classOf(size_t point) const { return labelClass(labels_.points[point]); }

  // Applies or reverts an edit and bumps the generation (unless the edit changed nothing).
  void apply(class LabelEdit& edit);
  void revert(class LabelEdit& edit);
  uint64_t generation() const { return generation_; }
  // The generation last written to the dataset (saveDocument) — dirty() compares against it.
  void markSaved() { savedGeneration_ = generation_; }
  bool dirty() const { return generation_ != savedGeneration_; }
  // Marks content that is not in the dataset (labels restored from a recovery file, propagated on load).
  void markUnsaved() { savedGeneration_ = ~uint64_t(0); }
  // Smallest instance id not used by any object or point (1 when none); throws lb::Error when all
  // 65535 are taken.
  uint16_t nextInstanceId() const;

 private:
  FrameLabels labels_;
  int64_t frameIndex_ = 0;
  size_t pointCount_ = 0;
  uint64_t generation_ = 0, savedGeneration_ = 0;
};

class LabelEdit {
 public:
  virtual ~LabelEdit() = default;
  virtual void apply(FrameLabels& labels) = 0;
  virtual void revert(FrameLabels& labels) = 0;
  // Translated text for the undo menu ("Paint ground", "Delete object 3", …).
  virtual std::string description() const = 0;
  // Consecutive edits with the same key >= 0 merge into one undo step (QUndoCommand::id()); -1 never merges.
  virtual int mergeKey() const { return -1; }
  // Absorbs `next`, which has just been applied after this one; returns false when it cannot.
  virtual bool mergeWith(LabelEdit& /*next*/) { return false; }
  // After the first apply: true when nothing changed (the GUI marks the command obsolete).
  virtual bool isNoOp() const { return false; }
};

// A fresh key for one brush stroke or one drag (all its updates share it), unique in the process.
int newMergeKey();

enum class AssignMode {
  Overwrite,      // every selected point takes the new label
  FillUnlabeled,  // only points of class unlabeled (0) take it
};

// Sets point labels: either one packed value for every index, or one value per index.
class PointLabelsEdit : public LabelEdit {
 public:
  PointLabelsEdit(std::vector<uint32_t> indices, uint32_t packedLabel, AssignMode mode,
                  std::string description, int mergeKey = -1);
  PointLabelsEdit(std::vector<uint32_t> indices, std::vector<uint32_t> packedLabels, AssignMode mode,
                  std::string description, int mergeKey = -1);
  void apply(FrameLabels& labels) override;
  void revert(FrameLabels& labels) override;
  std::string description() const override { return description_; }
  int mergeKey() const override { return mergeKey_; }
  bool mergeWith(LabelEdit& next) override;
  bool isNoOp() const override { return applied_ && changed_.empty(); }
  // Points this edit changed (after the first apply), in application order.
  const std::vector<uint32_t>& changedPoints() const { return changed_; }
  // The one packed label every point takes, when the edit assigns a single value (brush, eraser, …).
  std::optional<uint32_t> uniformLabel() const {
    return isUniform_ ? std::optional<uint32_t>(uniform_) : std::nullopt;
  }

 private:
  std::vector<uint32_t> indices_, requested_;  // the request, dropped after the first apply
  uint32_t uniform_ = 0;
  bool isUniform_ = true;
  AssignMode mode_;
  std::string description_;
  int mergeKey_;
  bool applied_ = false;
  std::vector<uint32_t> changed_, before_, after_;  // after_ is empty for a uniform value
};

// Creates, modifies (move, resize) or deletes one object, found by its id.
class ObjectEdit : public LabelEdit {
 public:
  static std::unique_ptr<ObjectEdit> create(Object object);
  static std::unique_ptr<ObjectEdit> remove(Object current);
  // `mergeKey` >= 0 merges the updates of one drag into one step.
  static std::unique_ptr<ObjectEdit> modify(Object before, Object after, int mergeKey = -1);
  void apply(FrameLabels& labels) override;
  void revert(FrameLabels& labels) override;
  std::string description() const override;
  int mergeKey() const override { return mergeKey_; }
  bool mergeWith(LabelEdit& next) override;
  bool isNoOp() const override { return before_ && after_ && *before_ == *after_; }
  const std::optional<Object>& before() const { return before_; }  // nullopt: the edit creates
  const std::optional<Object>& after() const { return after_; }    // nullopt: the edit deletes

 private:
  ObjectEdit(std::optional<Object> before, std::optional<Object> after, int mergeKey);
  std::optional<Object> before_, after_;
  int mergeKey_;
  size_t position_ = 0;  // where a removed object sat, so revert restores the order
};

// Several edits as one undo step (applied in order, reverted in reverse).
class CompoundEdit : public LabelEdit {
 public:
  CompoundEdit(std::string description, std::vector<std::unique_ptr<LabelEdit>> parts);
  void apply(FrameLabels& labels) override;
  void revert(FrameLabels& labels) override;
  std::string description() const override { return description_; }
  bool isNoOp() const override;
  const std::vector<std::unique_ptr<LabelEdit>>& parts() const { return parts_; }

 private:
  std::string description_;
  std::vector<std::unique_ptr<LabelEdit>> parts_;
};

// Factories for the labeling tools.
// Brush, lasso, rectangle: assign a class (instance 0) to the selected points.
std::unique_ptr<PointLabelsEdit> assignClassEdit(std::vector<uint32_t> points, uint16_t classId,
                                                 AssignMode mode, int mergeKey = -1);
// Assign class and instance.
std::unique_ptr<PointLabelsEdit> assignLabelEdit(std::vector<uint32_t> points, uint16_t classId,
                                                 uint16_t instance, AssignMode mode, int mergeKey = -1);
// Erase = assign unlabeled (class 0, instance 0) whatever the points had.
std::unique_ptr<PointLabelsEdit> eraseEdit(std::vector<uint32_t> points, int mergeKey = -1);
// The 3D object tool: the selected points become a new instance of `classId` (overwriting their labels)
// and an object with their centroid and bounding box is created.
std::unique_ptr<LabelEdit> createObjectEdit(const Frame& frame, const LabelDocument& doc,
                                            std::vector<uint32_t> points, uint16_t classId);
// Moves an object (centroid and box) by `delta` metres.
std::unique_ptr<ObjectEdit> moveObjectEdit(const Object& current, const Vec3d& delta, int mergeKey = -1);
// New box corners (min <= max per axis, lb::Error otherwise); the centroid is kept, clamped into the box.
std::unique_ptr<ObjectEdit> resizeObjectEdit(const Object& current, const Vec3d& min, const Vec3d& max,
                                             int mergeKey = -1);
// Deletes the object and clears its instance id from its points (they keep their class).
std::unique_ptr<LabelEdit> deleteObjectEdit(const LabelDocument& doc, uint32_t objectId);

}  // namespace lb
