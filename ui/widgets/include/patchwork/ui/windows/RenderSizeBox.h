#pragma once
// The render window's output size: the active view's size, a preset (HD, Full HD, 4K, square,
// A4 at 300 dpi) or a custom width x height. Saved with the scene (s3d `#@render-size`) as an
// undoable edit, so `patchwork-cli render` of the saved file makes the same picture.
#include "patchwork/core/Scene.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QSpinBox;

namespace editor {
class Editor;
}

namespace ui {

class RenderSizeBox : public QWidget {
    Q_OBJECT
public:
    explicit RenderSizeBox(editor::Editor* editor, QWidget* parent = nullptr);
    // The size asked for, or nullopt for the view's.
    std::optional<core::ImageSize> size() const;
    QComboBox* presetBox() const { return m_preset; }
    QSpinBox* widthBox() const { return m_width; }
    QSpinBox* heightBox() const { return m_height; }

private:
    void showDocumentSize(); // the document's size into the boxes
    void apply();            // the boxes' size into the document

    editor::Editor* m_editor;
    QComboBox* m_preset;
    QSpinBox* m_width;
    QSpinBox* m_height;
    bool m_showing = false; // filling the boxes from the document: no edit
};

} // namespace ui
