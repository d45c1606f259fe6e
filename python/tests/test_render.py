"""render_frame and render_clip against bhydro render."""
import numpy as np
import pytest

import bhydro
from conftest import small_scene

pytestmark = pytest.mark.skipif(not bhydro.has_render, reason="built without the renderer")


def test_render_frame_equals_cli_still(cli, scene_file, tmp_path):
    plt_image = pytest.importorskip("matplotlib.image")
    scene = small_scene(duration=0.2)
    # The 3D picture only: render_frame draws no title or time.
    scene["render"].update({"show_title": False, "show_time": False})
    path = scene_file(scene)
    cli("render", path, "--out", tmp_path / "still.png", "--width", 96, "--height", 64, "--samples", 0,
        "--fps", 10, "--quiet")
    still = np.rint(plt_image.imread(tmp_path / "still.png")[:, :, :3] * 255).astype(np.uint8)
    sim = bhydro.Simulation(path)
    sim.step(20)
    frame = sim.render_frame(96, 64, samples=0)
    assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # a picture, not a blank
    np.testing.assert_array_equal(frame, still)
    # Looking elsewhere gives another picture; the same view again the same one.
    other = sim.render_frame(96, 64, samples=0, eye=(0, -20, 10), target=(0, 0, 0))
    assert np.abs(other.astype(int) - frame).max() > 0
    np.testing.assert_array_equal(sim.render_frame(96, 64, samples=0, eye=(0, -20, 10), target=(0, 0, 0)), other)


def test_render_clip_writes_a_gif(tmp_path):
    sim = bhydro.Simulation(small_scene(duration=0.3))
    report = sim.render_clip(tmp_path / "clip.gif", width=64, height=48, fps=10, samples=0)
    assert report["frames"] == 3 and report["steps"] == 20
    assert (tmp_path / "clip.gif").stat().st_size > 100
    with pytest.raises(bhydro.Error, match="extension"):
        sim.render_clip(tmp_path / "clip.avi", width=64, height=48)
    with pytest.raises(bhydro.Error, match="width"):
        sim.render_frame(4, 4)
