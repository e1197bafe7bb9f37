#include "patchwork/ui/windows/RenderSizeBox.h"

#include "patchwork/editor/Editor.h"
#include "patchwork/render/RenderSettings.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

namespace ui {

namespace {

constexpr int kView = 0; // the presets' first entry
struct Preset {
    const char* name;
    int width, height;
};
// What product shots, screens, catalogues and prints ask for (A4 is 210 x 297 mm at 300 dpi).
constexpr Preset kPresets[] = {{"1280 x 720 (HD)", 1280, 720},
                               {"1920 x 1080 (Full HD)", 1920, 1080},
                               {"3840 x 2160 (4K UHD)", 3840, 2160},
                               {"1080 x 1080 (square)", 1080, 1080},
                               {"2480 x 3508 (A4 portrait, 300 dpi)", 2480, 3508},
                               {"3508 x 2480 (A4 landscape, 300 dpi)", 3508, 2480}};
constexpr int kCustom = 1 + int(std::size(kPresets));

} // namespace

RenderSizeBox::RenderSizeBox(editor::Editor* editor, QWidget* parent)
    : QWidget(parent), m_editor(editor) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_preset = new QComboBox(this);
    m_preset->setObjectName("renderSize");
    m_preset->addItem(tr("View size"));
    for (const Preset& p : kPresets)
        m_preset->addItem(tr(p.name));
    m_preset->addItem(tr("Custom"));
    m_preset->setToolTip(tr("The picture's size: the active view's, or one saved with the scene "
                            "(the camera's vertical field of view kept, the framing widened or "
                            "narrowed to the aspect)"));
    layout->addWidget(m_preset);
    auto* custom = new QHBoxLayout;
    m_width = new QSpinBox(this);
    m_height = new QSpinBox(this);
    for (QSpinBox* box : {m_width, m_height}) {
        box->setRange(1, render::kMaxImageSide);
        box->setSuffix(tr(" px"));
        box->setKeyboardTracking(false); // one edit when typing is done, not one a digit
    }
    m_width->setValue(1920); // what Custom starts from
    m_height->setValue(1080);
    m_width->setObjectName("renderWidth");
    m_height->setObjectName("renderHeight");
    custom->addWidget(m_width, 1);
    custom->addWidget(new QLabel(QStringLiteral("×"), this));
    custom->addWidget(m_height, 1);
    layout->addLayout(custom);

    connect(m_preset, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_showing)
            return;
        if (index > kView && index < kCustom) {
            const Preset& p = kPresets[index - 1];
            m_showing = true;
            m_width->setValue(p.width);
            m_height->setValue(p.height);
            m_showing = false;
        }
        apply();
    });
    for (QSpinBox* box : {m_width, m_height})
        connect(box, &QSpinBox::valueChanged, this, [this] {
            if (m_showing)
                return;
            m_showing = true;
            m_preset->setCurrentIndex(kCustom); // typed: custom, unless it is a preset again
            for (int k = 0; k < int(std::size(kPresets)); ++k)
                if (kPresets[k].width == m_width->value() && kPresets[k].height == m_height->value())
                    m_preset->setCurrentIndex(k + 1);
            m_showing = false;
            apply();
        });
    connect(editor->document(), &editor::Document::renderSizeChanged, this, &RenderSizeBox::showDocumentSize);
    connect(editor->document(), &editor::Document::sceneReset, this, &RenderSizeBox::showDocumentSize);
    showDocumentSize();
}

std::optional<core::ImageSize> RenderSizeBox::size() const {
    return m_editor->document()->scene().renderSize;
}

void RenderSizeBox::showDocumentSize() {
    const auto size = m_editor->document()->scene().renderSize;
    m_showing = true;
    int index = size ? kCustom : kView;
    if (size) {
        m_width->setValue(size->width);
        m_height->setValue(size->height);
        for (int k = 0; k < int(std::size(kPresets)); ++k)
            if (kPresets[k].width == size->width && kPresets[k].height == size->height)
                index = k + 1;
    }
    m_preset->setCurrentIndex(index);
    m_width->setEnabled(size.has_value());
    m_height->setEnabled(size.has_value());
    m_showing = false;
}

void RenderSizeBox::apply() {
    const bool view = m_preset->currentIndex() == kView;
    m_width->setEnabled(!view);
    m_height->setEnabled(!view);
    m_editor->setRenderSize(view ? std::nullopt
                                 : std::optional(core::ImageSize{m_width->value(), m_height->value()}));
}

} // namespace ui
