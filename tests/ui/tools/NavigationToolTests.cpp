// Camera navigation on a host without GL: orbiting keeps the target and the distance, panning
// moves eye and target together, orthographic views pan where the perspective one orbits, and
// the wheel zooms towards the surface point under the cursor, which stays under it.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/NavigationTool.h"

using namespace tool_tests;

TEST(NavigationTool, AMiddleDragOrbitsAboutTheTargetAtTheSameDistance) {
    Host host;
    ui::NavigationTool tool(host);
    const core::Camera before = host.camera();
    ASSERT_TRUE(tool.press(at({200, 150}, {200, 150}, Qt::MiddleButton)));
    tool.move(at({240, 130}, {200, 150}));
    tool.release(at({240, 130}));
    const core::Camera after = host.camera();
    EXPECT_EQ(after.target, before.target);
    EXPECT_NEAR(glm::length(after.eye - after.target), glm::length(before.eye - before.target), 1e-12);
    EXPECT_GT(glm::length(after.eye - before.eye), 0.1);
    tool.move(at({300, 100}, {240, 130})); // released: moves do nothing
    EXPECT_EQ(host.camera().eye, after.eye);
}

TEST(NavigationTool, ARightDragOrShiftMiddlePansAndOrthographicViewsPanInsteadOfOrbiting) {
    for (const auto& [kind, button, modifiers] :
         {std::tuple(editor::StandardView::Perspective, Qt::RightButton, Qt::KeyboardModifiers()),
          std::tuple(editor::StandardView::Perspective, Qt::MiddleButton, Qt::KeyboardModifiers(Qt::ShiftModifier)),
          std::tuple(editor::StandardView::Front, Qt::MiddleButton, Qt::KeyboardModifiers()),
          std::tuple(editor::StandardView::Front, Qt::LeftButton, Qt::KeyboardModifiers(Qt::AltModifier))}) {
        Host host(kind);
        ui::NavigationTool tool(host);
        const core::Camera before = host.camera();
        ASSERT_TRUE(tool.press(at({200, 150}, {200, 150}, button, modifiers)));
        tool.move(at({230, 170}, {200, 150}));
        const core::Camera after = host.camera();
        const glm::dvec3 shift = after.eye - before.eye;
        EXPECT_GT(glm::length(shift), 1e-3);
        EXPECT_LT(glm::length(after.target - before.target - shift), 1e-12); // both moved alike
        EXPECT_LT(glm::length(after.forward() - before.forward()), 1e-12);   // no turn
        EXPECT_LT(std::abs(glm::dot(shift, before.forward())), 1e-12);       // across the view
    }
}

TEST(NavigationTool, ALeftPressWithoutAltIsNotNavigation) {
    Host host;
    ui::NavigationTool tool(host);
    EXPECT_FALSE(tool.press(at({200, 150})));
    EXPECT_FALSE(tool.wheel({200, 150}, 0));
    EXPECT_EQ(host.cameraMoves, 0);
}

TEST(NavigationTool, TheWheelZoomsTowardsTheSurfaceUnderTheCursorWhichStaysThere) {
    Host host;
    ui::NavigationTool tool(host);
    const glm::dvec3 onSurface{1.2, -0.7, 0};
    const QPointF cursor = host.pixelOf(onSurface);
    const double before = glm::length(onSurface - host.camera().eye);
    ASSERT_TRUE(tool.wheel(cursor, 1));
    EXPECT_NEAR(glm::length(onSurface - host.camera().eye), ui::kZoomPerWheelStep * before, 1e-9);
    const QPointF still = host.pixelOf(onSurface);
    EXPECT_NEAR(still.x(), cursor.x(), 1e-6);
    EXPECT_NEAR(still.y(), cursor.y(), 1e-6);
    tool.wheel(cursor, -1); // and back out
    EXPECT_NEAR(glm::length(onSurface - host.camera().eye), before, 1e-9);
}
