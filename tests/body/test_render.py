"""Pictures rendered headless: a PNG of the scene and a GIF of a trial."""
import numpy as np
from PIL import Image

from body_helpers import table_body
from runtime.body import render
from runtime.body.interface import ActionRequest, Body
from runtime.body.spec import Target
from table_scene import ETIQUETTE, basket_scene


def test_png_of_the_scene(tmp_path):
    body = table_body("napkin")
    try:
        path = tmp_path / "scene.png"
        body.snapshot_png(str(path))
    finally:
        body.close()
    image = Image.open(path)
    assert image.format == "PNG" and image.size == (640, 480)
    colours = image.convert("RGB").getcolors(maxcolors=1 << 20)
    assert len(colours) > 50  # more than a blank background


def test_gif_of_a_trial_shows_motion(tmp_path):
    body = table_body("plate")
    try:
        body.start_recording(fps=5.0)
        record = body.execute(ActionRequest("pick-place", "plate", "right", ETIQUETTE["plate"]))
        path = tmp_path / "trial.gif"
        frames = body.record_gif(str(path))
    finally:
        body.close()
    assert record.executed
    gif = Image.open(path)
    assert frames >= record.duration_s * 5.0 - 2
    # The writer merges identical neighbouring frames (the robot at rest), never motion.
    assert gif.format == "GIF" and frames // 2 < gif.n_frames <= frames
    first = gif.convert("RGB").tobytes()
    gif.seek(gif.n_frames // 2)
    assert gif.convert("RGB").tobytes() != first


def test_the_picture_is_framed_on_the_robot_and_the_setting():
    """The segmentation mask says what each pixel shows: the tables, the basket and the
    objects cover a good part of the picture, the robot is in it whole enough to see, and
    the objects are spread over it rather than huddled in a corner."""
    body = table_body("glass")
    try:
        image, seg = body.picture()
        setting = set(body.world.fixtures) | set(body.world.objects.values())
        assert image.size == (640, 480) and seg.shape == (480, 640)
        assert np.isin(seg, list(setting)).mean() > 0.15
        assert (seg == body.robot.body).mean() > 0.05
        for name, obj in body.world.objects.items():
            assert (seg == obj).sum() > 40, name
        rows, cols = np.nonzero(np.isin(seg, list(body.world.objects.values())))
        assert 0.2 * 640 < cols.mean() < 0.8 * 640 and 0.2 * 480 < rows.mean() < 0.8 * 480
        assert cols.max() - cols.min() > 0.15 * 640
    finally:
        body.close()


def test_each_object_is_labelled_with_its_name():
    body = table_body("glass")
    try:
        labelled = np.asarray(body.picture()[0])
        bare = np.asarray(render.capture(body.world.client, body.view(), {})[0])
        view, proj = body.view().matrices(body.world.client, 640, 480)
        for name, point in body.labels().items():
            x, y = (int(v) for v in render._project(point, view, proj, 640, 480))
            patch = (slice(max(0, y - 14), y), slice(max(0, x - 20), x + 20))
            assert np.any(labelled[patch] != bare[patch]), name
            assert labelled[patch].min() < 60  # dark letters on the label
    finally:
        body.close()


def test_gif_follows_the_moves_of_the_base(tmp_path):
    body = Body(basket_scene(("plate", "knife")), state="right-ko")
    try:
        body.reset(["plate"])
        body.start_recording(fps=5.0)
        record = body.execute(ActionRequest("pick-place", "knife", None, Target("left", "plate")))
        frames = body.record_gif(str(tmp_path / "trial.gif"))
    finally:
        body.close()
    assert record.executed and record.base_moves, record.reason
    assert frames >= record.duration_s * 5.0 - 2


def test_gif_runs_as_long_as_the_trial_the_scene_still_while_nothing_moves(tmp_path):
    """An action at model time 4 s of a trial that ends 3 s after it: the frames before and
    after it show the scene still, so the GIF lasts the whole trial."""
    body = table_body("plate")
    try:
        body.start_recording(fps=5.0)
        record = body.execute(ActionRequest("pick-place", "plate", "right", ETIQUETTE["plate"], t=4.0))
        end = 4.0 + record.duration_s + 3.0
        frames = body.record_gif(str(tmp_path / "trial.gif"), until=end)
    finally:
        body.close()
    assert record.executed
    assert abs(frames - end * 5.0) <= 3
    gif = Image.open(tmp_path / "trial.gif")
    durations = []
    for k in range(gif.n_frames):
        gif.seek(k)
        durations.append(gif.info["duration"])
    # The writer merges identical neighbours into one long frame: the still start is one.
    assert durations[0] >= 3000 and abs(sum(durations) / 1000 - end) < 1.0
