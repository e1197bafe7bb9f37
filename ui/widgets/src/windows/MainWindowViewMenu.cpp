// The View menu: views, overlays, analysis shading, display tessellation, the render frame.
#include "patchwork/ui/windows/MainWindow.h"

#include "common/WidgetHelpers.h"
#include "patchwork/editor/Document.h"
#include "patchwork/ui/controllers/FileController.h"
#include "patchwork/ui/views/ViewLayout.h"
#include "patchwork/ui/views/Viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>

#include <optional>
#include <utility>

namespace ui {

void MainWindow::createViewMenu() {
    auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, const QString& tip,
                      auto slot) { return addMenuAction(menu, this, text, key, tip, slot); };
    auto* view = menuBar()->addMenu(tr("&View"));
    add(view, tr("Frame &All"), QKeySequence(Qt::Key_Home), tr("Fit the whole scene in every view"),
        [this] { m_views->forEachView([](Viewport& v) { v.frameAll(); }); });
    add(view, tr("&Frame Selection"), QKeySequence(Qt::Key_F),
        tr("Fit the selected points (or patch) in the active view"),
        [this] { m_views->activeView()->frameSelection(); });
    QAction* maximize = add(view, tr("&Maximize View"), QKeySequence(Qt::Key_Space),
                            tr("Show only the active view, or all four again"),
                            [this] { m_views->toggleMaximized(); });
    maximize->setCheckable(true);
    connect(m_views, &ViewLayout::maximizedChanged, maximize, &QAction::setChecked);
    // Space belongs to the views: in a dock it still presses buttons and ticks boxes.
    maximize->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_views->addAction(maximize);
    for (auto kind : {editor::StandardView::Perspective, editor::StandardView::Top,
                      editor::StandardView::Front, editor::StandardView::Right}) {
        const int key = Qt::Key_F1 + int(kind) + 1; // F2..F5: make a view active
        add(view, tr("%1 View").arg(QString::fromLatin1(editor::viewName(kind))),
            QKeySequence(key), tr("Make this view the active one"), [this, kind] {
                m_views->setActiveView(m_views->view(kind));
                m_views->activeView()->setFocus();
            });
    }
    view->addSeparator();
    auto toggle = [&](const QString& text, bool on, const QString& tip, auto apply) {
        QAction* a = view->addAction(text);
        a->setCheckable(true);
        a->setChecked(on);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        connect(a, &QAction::toggled, this, apply);
        return a;
    };
    m_orthographicAction =
        toggle(tr("&Orthographic"), false,
               tr("Parallel projection (the render window traces it orthographically too)"),
               [this](bool on) { viewport()->setOrthographic(on); });
    m_orthographicAction->setShortcut(QKeySequence(Qt::Key_5));
    // A scene opened with an orthographic camera shows the toggle on.
    connect(m_document, &editor::Document::viewCameraChanged, this, [this] {
        const QSignalBlocker quiet(m_orthographicAction);
        m_orthographicAction->setChecked(m_document->viewCamera().orthographic());
    });
    toggle(tr("Control &Net"), true, tr("Show control points and net lines"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowControlNet(on); }); });
    QAction* allNets = toggle(tr("Nets and Trims of &All Patches"), true,
                              tr("Off: only the current patch's (as after opening a STEP or IGES file)"),
                              [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setAllPatchOverlays(on); }); });
    connect(m_files, &FileController::cadModelRead, allNets, [allNets] { allNets->setChecked(false); });
    toggle(tr("&Grid and Axes"), true, tr("Show the ground grid and the axes"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowGrid(on); }); });
    toggle(tr("&Render Frame"), true,
           tr("Dim what a render at the scene's render size leaves out (Render window: Size)"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowRenderFrame(on); }); });
    toggle(tr("View T&itles"), true, tr("Each view's name, and the active view's outline"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowTitle(on); }); });
    toggle(tr("&Knot Isolines"), false, tr("Draw the surface curves at every knot"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowIsolines(on); }); });
    toggle(tr("&Trim Curves"), true, tr("Draw the trim loops on their surfaces"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowTrimCurves(on); }); })
        ->setShortcut(QKeySequence(Qt::Key_T));
    toggle(tr("&Bounding Boxes"), false,
           tr("Show the direct method's subdivision boxes, coloured by depth"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowBoxes(on); }); })
        ->setShortcut(QKeySequence(Qt::Key_B));
    toggle(tr("Tessellation &Wireframe"), false, tr("Show the display mesh's triangles"),
           [this](bool on) { m_views->forEachView([on](Viewport& v) { v.setShowWireframe(on); }); })
        ->setShortcut(QKeySequence(Qt::Key_W));
    // Analysis shading, the ray tracer's maps (render --shade), in every view.
    auto* analysis = view->addMenu(tr("&Analysis"));
    auto* analysisGroup = new QActionGroup(this);
    using Mode = render::AnalysisMode;
    for (auto [mode, text] : {std::pair(std::optional<Mode>{}, tr("&Off (lighting)")),
                              std::pair(std::optional(Mode::Gaussian), tr("&Gaussian Curvature")),
                              std::pair(std::optional(Mode::Mean), tr("&Mean Curvature")),
                              std::pair(std::optional(Mode::MaxPrincipal), tr("Ma&x Principal Curvature")),
                              std::pair(std::optional(Mode::MinPrincipal), tr("Mi&n Principal Curvature")),
                              std::pair(std::optional(Mode::Zebra), tr("&Zebra Stripes")),
                              std::pair(std::optional(Mode::Isophote), tr("&Isophotes")),
                              std::pair(std::optional(Mode::Normal), tr("Nor&mals"))}) {
        QAction* a = analysis->addAction(text);
        a->setCheckable(true);
        a->setChecked(!mode);
        analysisGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, mode = mode] {
            m_views->forEachView([&](Viewport& v) { v.setAnalysis(mode); });
        });
    }
    auto* quality = view->addMenu(tr("Display &Tessellation"));
    auto* group = new QActionGroup(this);
    for (int steps : {2, 4, 8, 16, 32}) {
        QAction* a = quality->addAction(tr("%1 steps per span").arg(steps));
        a->setCheckable(true);
        a->setChecked(steps == viewport()->displayTessellation());
        group->addAction(a);
        connect(a, &QAction::triggered, this,
                [this, steps] {
                    m_views->forEachView([steps](Viewport& v) { v.setDisplayTessellation(steps); });
                });
    }
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());

}

} // namespace ui
