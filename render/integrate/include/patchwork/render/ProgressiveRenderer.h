#pragma once
// Progressive, cancellable rendering on a QThreadPool for the GUI. The GUI thread never waits:
// building the Embree scene and rendering tiles run in the pool, results come back as queued
// calls tagged by generation, and a new start() makes every older result stale (dropped).
#include "patchwork/render/Film.h"
#include "patchwork/render/RenderScene.h"
#include "patchwork/render/TileRenderer.h"

#include <QElapsedTimer>
#include <QObject>
#include <QThreadPool>

#include <memory>

namespace render {

class ProgressiveRenderer : public QObject {
    Q_OBJECT
public:
    explicit ProgressiveRenderer(QObject* parent = nullptr);
    ~ProgressiveRenderer() override; // cancels, then waits for running tiles to stop

    // Starts rendering the snapshot; any render under way is cancelled at once.
    void start(std::shared_ptr<const core::Scene> scene, const RenderJob& job);
    void cancel();

    bool isRunning() const;
    quint64 generation() const { return m_generation; }
    // The current render's film: read only pixels of tiles reported by tileFinished.
    const Film* film() const;
    RenderStats stats() const;
    const RenderJob* job() const;
    int passCount() const;

signals:
    void tileFinished(quint64 generation, int pass, int x, int y, int width, int height);
    void passFinished(quint64 generation, int pass, int passCount, int samplesPerPixel);
    void progressChanged(quint64 generation, double fraction);
    void finished(quint64 generation);
    void failed(quint64 generation, const QString& message);

private:
    struct Run;
    void onSceneBuilt(const std::shared_ptr<Run>& run, std::shared_ptr<const RenderScene> scene);
    void startPass(const std::shared_ptr<Run>& run);
    void onTileDone(const std::shared_ptr<Run>& run, const Tile& tile, const RayStats& stats,
                    bool complete);

    QThreadPool m_pool;
    quint64 m_generation = 0;
    std::shared_ptr<Run> m_run;
    std::shared_ptr<const RenderScene> m_lastScene; // donates unchanged patch geometry
};

} // namespace render
