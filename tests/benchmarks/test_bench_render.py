"""Rendering a stereo pair with ground-truth depth at 640x480, and stepping the AGV's physics.

- ``render.pair``: CPU time (all threads) of one ``SimStereoRig.read()`` (left RGB + left depth
  in one pass, right RGB, truth and calibration) against the naive way with ``mujoco.Renderer``
  (three passes: left RGB, right RGB, left depth) on the same model. Target: no slower. CPU
  time, because wall time on a shared machine swings with everybody else's load.
- ``render.budget``: wall time per pair against the issue's floor of 50 pairs/s (20 ms), target
  <= 1 (meaningful on an otherwise idle machine; the load average is printed with it).
- ``render.cpu``: CPU time per pair against the 2 cores x 20 ms that budget allows.
- ``render.quality.*``: what a scenario's quality settings cost, against the defaults (CPU time,
  robust to the load of a shared machine).
- ``render.texture.bricks_2048``: building the brick texture of ``gen-moving-v3:0``'s walls
  (2048 texels over a 12 m tile) against its floor's band-limited noise of the same size, timed
  interleaved (an FFT filter of the image: O(N log N) in its texels). Bricks build a noise
  field of their own (most of their time, and what swings with the machine's load) and then
  the bond: 2.6-6.8 times it in four runs on the shared 2-core machine. Target: at most 10
  times it (comparing every texel with every brick end of its row took 15.8 times it, 9.3 s,
  on the same machine).
- ``physics.step``: one controller update + ``mj_step`` of the AGV model against the simulated
  time step (ratio = fraction of real time spent; 1/ratio = real-time factor).
"""

import os
import time

import numpy as np

from sim.scenario.loading import load_scenario
from sim.world.mj import load_mujoco
from sim.world.rig import SimStereoRig
from sim.world.textures import make_texture

SIZE = (640, 480)
QUALITY = {
    "shadows": {"render": {"shadows": True, "shadow_size": 2048}},
    "multisamples4": {"render": {"multisamples": 4}},
    "texture1024": {"render": {"texture_size": 1024}},
    "lens_distortion": None,  # the calibration session's lens: remaps and truth resampling
}


def _variant(spec, fields):
    data = spec.model_dump(mode="json")
    for key, value in fields.items():
        data[key] = {**data[key], **value}
    return type(spec).model_validate(data)


def _cpu_time(fn, n: int = 30) -> float:
    """CPU seconds (all threads) per call of ``fn``, after one warm-up call."""
    fn()
    t0 = time.process_time()
    for _ in range(n):
        fn()
    return (time.process_time() - t0) / n


def test_render_pair_with_truth(report, timings):
    mj = load_mujoco()
    spec = load_scenario("cluttered-room-v0")
    rig = SimStereoRig(spec)
    naive = mj.Renderer(rig.model, SIZE[1], SIZE[0])

    def naive_pair():
        naive.disable_depth_rendering()
        for cam in (rig.scene.cam_left, rig.scene.cam_right):
            naive.update_scene(rig.data, cam)
            naive.render()
        naive.enable_depth_rendering()
        naive.update_scene(rig.data, rig.scene.cam_left)
        naive.render()

    lens = load_scenario("calib-session-v0").lens
    quality = {name: SimStereoRig(spec.model_copy(update={"lens": lens}) if fields is None
                                  else _variant(spec, fields))
               for name, fields in QUALITY.items()}
    pair = timings({"rig": rig.read}, repeat=20).median("rig")
    cpu = {name: _cpu_time(q.read) for name, q in {"rig": rig, **quality}.items()}
    naive_cpu = _cpu_time(naive_pair)
    print()
    report("render.pair_640x480", 1e3 * cpu["rig"], "ms CPU", 1e3 * naive_cpu, target=1.0)
    report("render.budget_640x480", 1e3 * pair, "ms", 20.0, target=1.0)
    report("render.cpu_640x480", 1e3 * cpu["rig"], "ms", 2 * 20.0, target=1.0)
    print(f"render: {1 / pair:.1f} pairs/s with truth at 640x480 ({os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.1f})")
    for name in quality:
        report(f"render.quality.{name}", 1e3 * cpu[name], "ms CPU", 1e3 * cpu["rig"])
    for q in quality.values():
        q.close()
    naive.close()
    rig.close()


def test_texture_build_time_against_noise(report, timings):
    spec = load_scenario("gen-moving-v3:0")
    size = spec.render.texture_size

    def build(tex, colour):
        return lambda: make_texture(tex, colour, size, np.random.default_rng(0))

    samples = timings({"floor": build(spec.floor.texture, spec.floor.colour),
                       "walls": build(spec.walls.texture, spec.walls.colour)},
                      repeat=5, warmup=1)
    print()
    report(f"render.texture.{spec.walls.texture.kind}_{size}", 1e3 * samples.median("walls"),
           "ms", 1e3 * samples.median("floor"), target=10.0, ratio=samples.ratio("walls", "floor"))


def test_physics_steps_per_second(report):
    mj = load_mujoco()
    rig = SimStereoRig(load_scenario("cluttered-room-v0"))
    rig.agv.command(0.4, 0.5)
    ts = rig.timestep
    n = 5000
    t0 = time.perf_counter()
    for _ in range(n):
        rig.agv.apply(ts)
        mj.mj_step(rig.model, rig.data)
    step = (time.perf_counter() - t0) / n
    print()
    report("physics.step", 1e6 * step, "us", 1e6 * ts)
    print(f"physics: {1 / step:.0f} steps/s, {ts / step:.0f}x real time; a 0.1 s control period "
          f"({round(0.1 / ts)} steps) costs {1e3 * step * round(0.1 / ts):.2f} ms")
    rig.close()
