// The rubber band on a host without GL: the points whose pixels fall inside the rectangle are
// selected, Shift adds them to the selection, a press without Shift clears it.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/RubberBandTool.h"

#include <QRubberBand>

using namespace tool_tests;

TEST(RubberBandTool, SelectsThePointsInsideTheRectangleAndShiftAdds) {
    Host host;
    ui::RubberBandTool tool(host);
    editor::Document& document = host.toolDocument();
    document.setSelectedPoints({{host.patch(), 0, 0}});
    // Around the two corners at y = 2 (their pixels, worked out from the camera's frame).
    const QPointF a = host.pixelOf({-2, 2, 0}), b = host.pixelOf({2, 2, 0});
    const QPointF from(a.x() - 10, a.y() - 10), to(b.x() + 10, b.y() + 10);
    ASSERT_TRUE(tool.press(at(from)));
    EXPECT_TRUE(document.selectedPoints().empty()); // no Shift: the press clears it
    tool.move(at(to, from));
    const auto* band = host.toolWidget()->findChild<QRubberBand*>();
    ASSERT_TRUE(band);
    EXPECT_TRUE(band->isVisibleTo(host.toolWidget()));
    EXPECT_EQ(band->geometry(), QRect(from.toPoint(), to.toPoint()).normalized());
    tool.release(at(to));
    EXPECT_FALSE(band->isVisibleTo(host.toolWidget()));
    const editor::ControlPointRef topLeft{host.patch(), 0, 1}, topRight{host.patch(), 1, 1};
    const auto selected = document.selectedPoints();
    EXPECT_EQ(selected.size(), 2u);
    for (const auto& corner : {topLeft, topRight})
        EXPECT_NE(std::find(selected.begin(), selected.end(), corner), selected.end());

    // Shift: the bottom-left corner joins them.
    const QPointF c = host.pixelOf({-2, -2, 0});
    const auto shift = Qt::KeyboardModifiers(Qt::ShiftModifier);
    ASSERT_TRUE(tool.press(at(c - QPointF(5, 5), {}, Qt::LeftButton, shift)));
    tool.release(at(c + QPointF(5, 5), {}, Qt::LeftButton, shift));
    EXPECT_EQ(document.selectedPoints().size(), 3u);
    EXPECT_EQ(document.selectedPoints().back(), (editor::ControlPointRef{host.patch(), 0, 0}));
}

TEST(RubberBandTool, AnEmptyRectangleSelectsNothingAndCancelHidesTheBand) {
    Host host;
    ui::RubberBandTool tool(host);
    ASSERT_TRUE(tool.press(at({5, 5})));
    tool.cancel();
    EXPECT_FALSE(tool.active());
    tool.release(at({30, 30}));
    EXPECT_TRUE(host.toolDocument().selectedPoints().empty());
    EXPECT_FALSE(tool.press(at({5, 5}, {}, Qt::RightButton)));
}
