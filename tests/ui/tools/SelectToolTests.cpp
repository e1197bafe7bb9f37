// The select tool on a host without GL: picking, Shift, dragging in the view plane and along an
// axis, a typed distance, Esc, and what hovering says. Expected positions come from the rays
// through the pixels meeting the plane the point moves in, not from the tool's own geometry.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/SelectTool.h"

using namespace tool_tests;

namespace {

struct SelectToolTest : ::testing::Test {
    Host host;
    ui::SelectTool tool{host};
    const glm::dvec3 corner{2, 2, 0};
    QPointF cornerPixel() const { return host.pixelOf(corner); }
    void drag(QPointF from, QPointF to, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        ASSERT_TRUE(tool.press(at(from, from, Qt::LeftButton, modifiers)));
        tool.move(at(to, from));
        tool.release(at(to, to));
    }
};

} // namespace

TEST_F(SelectToolTest, AClickPicksThePointUnderTheCursorAndShiftAddsAndRemoves) {
    ASSERT_EQ(host.point(1, 1), corner);
    ASSERT_TRUE(tool.press(at(cornerPixel() + QPointF(3, -2))));
    tool.release(at(cornerPixel()));
    const editor::ControlPointRef picked{host.patch(), 1, 1}, other{host.patch(), 0, 0};
    EXPECT_EQ(host.toolDocument().selectedPoints(), std::vector{picked});
    const QPointF otherPixel = host.pixelOf({-2, -2, 0});
    tool.press(at(otherPixel, otherPixel, Qt::LeftButton, Qt::ShiftModifier));
    tool.release(at(otherPixel));
    EXPECT_EQ(host.toolDocument().selectedPoints(), (std::vector{picked, other}));
    tool.press(at(cornerPixel(), cornerPixel(), Qt::LeftButton, Qt::ShiftModifier));
    tool.release(at(cornerPixel()));
    EXPECT_EQ(host.toolDocument().selectedPoints(), std::vector{other});
    EXPECT_EQ(host.point(1, 1), corner); // clicks move nothing
}

TEST_F(SelectToolTest, AClickOnTheSurfaceOffThePointsMakesItCurrentAndClearsTheSelection) {
    host.toolDocument().setSelectedPoints({{host.patch(), 0, 0}});
    const QPointF middle = host.pixelOf({0.3, -0.4, 0});
    EXPECT_TRUE(tool.press(at(middle)));
    EXPECT_TRUE(host.toolDocument().selectedPoints().empty());
    EXPECT_EQ(host.toolDocument().currentPatch(), host.patch());
    EXPECT_FALSE(tool.press(at({2, 2}))); // empty space: the rubber band's
}

TEST_F(SelectToolTest, ADragMovesThePointInThePlaneFacingTheCameraAsOneUndoStep) {
    const QPointF to = cornerPixel() + QPointF(37, 21);
    drag(cornerPixel(), to);
    // The point stays in z = 0 (the plane through it facing this camera) under the cursor.
    EXPECT_LT(glm::length(host.point(1, 1) - host.onPlane(to)), 1e-9);
    EXPECT_TRUE(host.status.contains("Moving 1 point"));
    host.toolDocument().undo();
    EXPECT_EQ(host.point(1, 1), corner);
    EXPECT_FALSE(host.toolDocument().canUndo()); // one step for the whole drag
}

TEST_F(SelectToolTest, HoldingXMovesAlongXOnlyAndATypedDistanceMovesExactlyThatFar) {
    QKeyEvent x = key(Qt::Key_X, "x");
    ASSERT_TRUE(tool.key(&x));
    const QPointF to = cornerPixel() + QPointF(30, 25);
    ASSERT_TRUE(tool.press(at(cornerPixel())));
    tool.move(at(to, cornerPixel()));
    const glm::dvec3 moved = host.point(1, 1);
    EXPECT_EQ(moved.y, 2.0);
    EXPECT_EQ(moved.z, 0.0);
    EXPECT_NEAR(moved.x, host.onPlane(to).x, 1e-9); // x as under the cursor
    EXPECT_TRUE(typeNumber("-0.75", [&](QKeyEvent* e) { return tool.key(e); }));
    EXPECT_EQ(host.point(1, 1), glm::dvec3(1.25, 2, 0));
    tool.release(at(to));
    EXPECT_EQ(host.point(1, 1), glm::dvec3(1.25, 2, 0)); // the release changes nothing more
    host.toolDocument().undo();
    EXPECT_EQ(host.point(1, 1), corner);
}

TEST_F(SelectToolTest, EscDuringADragPutsEverythingBackAndLeavesNoStep) {
    ASSERT_TRUE(tool.press(at(cornerPixel())));
    tool.move(at(cornerPixel() + QPointF(40, 0), cornerPixel()));
    ASSERT_NE(host.point(1, 1), corner);
    QKeyEvent esc = key(Qt::Key_Escape);
    EXPECT_TRUE(tool.key(&esc));
    EXPECT_EQ(host.point(1, 1), corner);
    EXPECT_FALSE(host.toolDocument().canUndo());
    tool.move(at(cornerPixel() + QPointF(60, 0)));
    EXPECT_EQ(host.point(1, 1), corner); // the drag is over
}

TEST_F(SelectToolTest, ASmallTremorIsAClickNotADrag) {
    ASSERT_TRUE(tool.press(at(cornerPixel())));
    tool.move(at(cornerPixel() + QPointF(1, 1)));
    tool.release(at(cornerPixel() + QPointF(1, 1)));
    EXPECT_EQ(host.point(1, 1), corner);
}

TEST_F(SelectToolTest, HoveringNamesThePointOrTheSurfaceParameters) {
    EXPECT_TRUE(tool.hover(at(cornerPixel())));
    EXPECT_TRUE(host.hover.contains("control point (1, 1) at (2, 2, 0)")) << host.hover.toStdString();
    const glm::dvec3 p{0.5, -1, 0};
    tool.hover(at(host.pixelOf(p)));
    const glm::dvec2 uv = uvOnSquare(p);
    EXPECT_TRUE(host.hover.contains(QString("(u, v) = (%1, %2)").arg(uv.x, 0, 'f', 4).arg(uv.y, 0, 'f', 4)))
        << host.hover.toStdString();
    tool.hover(at({1, 1}));
    EXPECT_TRUE(host.hover.isEmpty());
}
