// The order in which a view's tools see events, on a host without GL: navigation before a
// one-use tool, a one-use tool before picking, the gizmo before the point under it, the
// rubber band last; the tool that took a press keeps the mouse and gets keys first; a finished
// tool is dropped after the event that finished it.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/CurveTool.h"
#include "patchwork/ui/tools/HoleTool.h"
#include "patchwork/ui/tools/ToolChain.h"

#include <QRubberBand>

using namespace tool_tests;

namespace {
bool noTrims(Host& host) { return host.toolDocument().patch(host.patch())->trims.empty(); }
void click(ui::ToolChain& chain, QPointF p, Qt::MouseButton button = Qt::LeftButton) {
    chain.press(at(p, p, button));
    chain.release(at(p, p, button));
}
} // namespace

TEST(ToolChain, AMiddleDragOrbitsEvenWhileAHoleIsBeingDrawn) {
    Host host;
    ui::ToolChain chain(host);
    chain.setTool(std::make_unique<ui::HoleTool>(host, ui::HoleTool::Shape::Round));
    chain.press(at({200, 150}, {200, 150}, Qt::MiddleButton));
    chain.move(at({240, 150}, {200, 150}));
    chain.release(at({240, 150}, {}, Qt::MiddleButton));
    EXPECT_GT(host.cameraMoves, 0);
    ASSERT_TRUE(chain.tool()); // still waiting for its press on a patch
    EXPECT_TRUE(noTrims(host));
}

TEST(ToolChain, AOneUseToolHasTheLeftButtonAndIsDroppedWhenFinished) {
    Host host;
    ui::ToolChain chain(host);
    chain.setTool(std::make_unique<ui::HoleTool>(host, ui::HoleTool::Shape::Round));
    const QPointF corner = host.pixelOf({2, 2, 0}); // a control point: not picked now
    const QPointF centre = host.pixelOf({0, 0, 0});
    chain.press(at(centre));
    chain.move(at(host.pixelOf({0.5, 0, 0}), centre));
    EXPECT_TRUE(chain.tool()); // not finished before the release
    chain.release(at(host.pixelOf({0.5, 0, 0})));
    EXPECT_FALSE(chain.tool());
    EXPECT_EQ(host.cursor, Qt::ArrowCursor);
    EXPECT_FALSE(noTrims(host));
    EXPECT_TRUE(host.toolDocument().selectedPoints().empty());
    click(chain, corner); // back to picking
    EXPECT_EQ(host.toolDocument().selectedPoints().size(), 1u);
}

TEST(ToolChain, TheGizmoComesBeforeThePointUnderItAndTheRubberBandLast) {
    Host host;
    ui::ToolChain chain(host);
    host.toolDocument().setSelectedPoints({{host.patch(), 1, 1}});
    // The gizmo's x arrow starts at the selected corner: a press there drags along x.
    const auto g = chain.gizmo();
    ASSERT_TRUE(g);
    const QPointF onArrow = host.pixelOf(g->pivot + glm::dvec3(0.6 * g->length, 0, 0));
    chain.press(at(onArrow));
    chain.move(at(onArrow + QPointF(20, 20), onArrow));
    chain.release(at(onArrow + QPointF(20, 20)));
    EXPECT_EQ(host.point(1, 1).y, 2.0); // along x only: the arrow, not a free drag
    EXPECT_GT(host.point(1, 1).x, 2.0);
    // Empty space: the rubber band (the press clears the selection).
    chain.press(at({3, 3}));
    EXPECT_TRUE(host.toolDocument().selectedPoints().empty());
    EXPECT_TRUE(host.toolWidget()->findChild<QRubberBand*>()->isVisibleTo(host.toolWidget()));
    chain.release(at({10, 10}));
}

TEST(ToolChain, KeysGoToTheToolHoldingTheMouseThenToTheOneInChargeThenAxes) {
    Host host;
    ui::ToolChain chain(host);
    chain.setTool(std::make_unique<ui::CurveTool>(host));
    click(chain, {150, 150});
    click(chain, {250, 100});
    QKeyEvent enter = key(Qt::Key_Return);
    EXPECT_TRUE(chain.key(&enter)); // the curve tool's
    EXPECT_FALSE(chain.tool());     // finished, dropped
    EXPECT_EQ(host.toolDocument().scene().curves.size(), 1u);
    // X now holds the axis for the next drag (the select tool's), and is taken.
    QKeyEvent x = key(Qt::Key_X, "x");
    EXPECT_TRUE(chain.key(&x));
    host.toolDocument().setSelectedPoints({});
    const QPointF corner = host.pixelOf({-2, -2, 0});
    chain.press(at(corner));
    chain.move(at(corner + QPointF(20, -30), corner));
    chain.release(at(corner + QPointF(20, -30)));
    EXPECT_EQ(host.point(0, 0).y, -2.0);
    EXPECT_GT(host.point(0, 0).x, -2.0);
    QKeyEvent a = key(Qt::Key_A, "a");
    EXPECT_FALSE(chain.key(&a)); // no tool's: the view passes it on
}

TEST(ToolChain, ASecondButtonDuringADragDoesNotStealTheMouse) {
    Host host;
    ui::ToolChain chain(host);
    const QPointF corner = host.pixelOf({2, 2, 0});
    chain.press(at(corner));
    chain.press(at(corner, corner, Qt::RightButton)); // ignored: the drag keeps the mouse
    chain.move(at(corner + QPointF(30, 0), corner));
    EXPECT_EQ(host.cameraMoves, 0);
    EXPECT_GT(host.point(1, 1).x, 2.0);
    chain.release(at(corner + QPointF(30, 0)));
}
