#pragma once
// A render worker (view/render_worker.h) on builtin:spheres at 40x32, one thread, for the
// worker's tests: jobs sent under fresh ids, the newest frame taken once the worker has them.
#include <gtest/gtest.h>

#include <memory>

#include "renderer/transfer_function.h"
#include "view/render_worker.h"
#include "view/scene.h"

namespace tcvol::test {

constexpr double kWorkerWait = 120;  // seconds: a bound for a stuck worker, never a pass criterion

struct WorkerFixture {
  SceneOptions options;
  std::unique_ptr<ui::RenderWorker> worker;
  ui::RenderJob base;
  std::uint64_t nextId = 1;

  WorkerFixture() {
    options.volume = "builtin:spheres";
    Scene scene = loadScene(options);
    base.settings.width = 40;
    base.settings.height = 32;
    base.settings.threads = 1;
    base.tf = std::make_shared<TransferFunction>(scene.tf);
    base.tfVersion = 1;
    worker = std::make_unique<ui::RenderWorker>(std::move(scene), options);
  }
  // Sends `job` under a new id and returns the newest frame once the worker has taken it
  // (settle: once it has nothing left to do for it).
  ui::RenderedFrame run(ui::RenderJob job, bool settle = false) {
    job.id = nextId++;
    worker->submit(job);
    EXPECT_TRUE(worker->waitFor(job.id, kWorkerWait));
    if (settle) EXPECT_TRUE(worker->waitSettled(kWorkerWait));
    ui::RenderedFrame f;
    worker->takeFrame(f);
    last = job;
    return f;
  }
  ui::RenderJob last;
};

}  // namespace tcvol::test
