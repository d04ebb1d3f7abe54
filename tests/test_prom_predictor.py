"""prom_predictor over real Fast DDS: the installed node in its own process, fed images by this test's probe (or by
camera_replay's node), watched on /prom/prediction, /prom/prediction_image and /diagnostics.

The model is the copy-last fixture of prom_testing.fixture_model (the shipped model's I/O contract), so every
predicted frame must be the newest input frame as the node converted it: this checks decoding and resizing too.
"""
from __future__ import annotations

import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from prom_predictor.config import DEFAULT_MODEL
from prom_predictor.model_card import load_card
from prom_predictor.stream import Window, decode_image, to_model_input
from prom_testing.fixture_model import write_fixture_model
from prom_testing.harness import NodeProcess, Probe, executable
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import SetParameters
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CompressedImage, Image

from prom_msgs.msg import Prediction
from prom_predictor import node as node_module

REPO = Path(__file__).resolve().parents[1]

NS = 1_000_000_000
PERIOD_NS = 100_000_000  # the fixture's frame period
BASE_NS = 1_000 * NS
H, W = 96, 128  # camera frames; the model's are 64×64


@pytest.fixture(scope='module')
def card(tmp_path_factory):
    return load_card(write_fixture_model(tmp_path_factory.mktemp('model'), latent_shape=(4, 8, 8)))


def scene(i: int) -> np.ndarray:
    """Camera frame i of a generated video: a bright square sliding right over a dark ramp, uint8 (H, W)."""
    frame = np.tile(np.linspace(10, 60, W).astype(np.uint8), (H, 1))
    frame[30:60, 5 + 3 * i % 90:35 + 3 * i % 90] = 230
    return frame


def image(i: int, stamp_ns: int, encoding: str = 'mono8', data: bytes | None = None, step: int = W) -> Image:
    msg = Image(height=H, width=W, encoding=encoding, step=step, data=scene(i).tobytes() if data is None else data)
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, NS)
    msg.header.frame_id = 'camera_optical_frame'
    return msg


def stamp(t) -> int:
    return t.sec * NS + t.nanosec


RELIABLE = {'reliability': 'reliable', 'depth': 100}  # so that exact counts can be asserted


DEPTH = 100  # the probe's publisher and subscriptions keep every message of a test: no loss however late a reader is


def start(card, probe, namespace: str = '', **params):
    """The node with the fixture model, once the probe's publisher is matched with its subscription."""
    node = NodeProcess('prom_predictor', params={'model': str(card.root / 'card.json'), **params},
                       remaps={'__ns': namespace} if namespace else None)
    try:  # a node that fails to come up must not outlive the test (it would talk on the next test's topics)
        compressed = params.get('image_transport') == 'compressed'   # image_transport's name: <topic>/compressed
        publisher = probe.publisher(CompressedImage if compressed else Image,
                                    f'{namespace}/camera/image_raw' + ('/compressed' if compressed else ''), DEPTH)
        matched = probe.wait_until(lambda: publisher.get_subscription_count() > 0 or not node.running(), 30)
        assert matched and node.running(), node.output()
        # The node's side of discovery: once its first /diagnostics reaches the probe, its other publishers (same
        # participant, same discovery exchange) are matched with the probe's subscriptions too. On sim time nothing is
        # published before /clock runs: there the endpoints being discovered has to do.
        topics = [f'{namespace}/prom/prediction', '/diagnostics']
        assert probe.wait_until(lambda: all(probe.node.count_publishers(t) for t in topics), 30), node.output()
        if not params.get('use_sim_time'):
            heard = probe.collect(DiagnosticArray, '/diagnostics')
            assert probe.wait_until(lambda: bool(heard) or not node.running(), 30) and node.running(), node.output()
        else:
            time.sleep(0.5)
    except BaseException:
        node.__exit__()
        raise
    return node, publisher


def publish(publisher, messages, rate: float = 60.0) -> None:
    for msg in messages:
        publisher.publish(msg)
        time.sleep(1.0 / rate)


def last_status(diagnostics) -> dict[str, str]:
    statuses = [s for a in diagnostics for s in a.status if s.name == 'prom_predictor: prediction']
    assert statuses, 'no prom_predictor status on /diagnostics'
    return {kv.key: kv.value for kv in statuses[-1].values} | {'_message': statuses[-1].message,
                                                                '_level': str(statuses[-1].level[0])}


def test_a_camera_at_the_model_pace_finds_each_next_window_encoded_ahead_on_onnxruntime_ahead(probe):
    """After each prediction the node encodes the next window's first n_in - 1 frames (once its subscribers have had
    the CPU); when that window completes, only the rest runs, counted in /diagnostics as windows_encoded_ahead."""
    shipped = REPO / DEFAULT_MODEL
    if not shipped.is_file():
        pytest.skip(f'{shipped.relative_to(REPO)} is not shipped yet')
    model = load_card(shipped)
    assert 'onnxruntime_ahead' in model.backends, 'the shipped card is exported with the cut graph'
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', DEPTH)
    node = NodeProcess('prom_predictor', params={'backend': 'onnxruntime_ahead', **RELIABLE})
    publisher = probe.publisher(Image, '/camera/image_raw', DEPTH)
    windows = 21
    with node:
        assert probe.wait_until(lambda: publisher.get_subscription_count() > 0 or not node.running(), 60)
        assert probe.wait_until(lambda: bool(diagnostics) or not node.running(), 30) and node.running(), node.output()
        period = round(model.frame_period * NS)
        for i in range(model.n_in + windows - 1):   # one frame per tick, at the tick's pace
            publisher.publish(image(i, BASE_NS + i * period))
            time.sleep(model.frame_period)
        def done() -> bool:   # every window predicted, or skipped for a newer one on a loaded machine
            status = last_status(diagnostics)
            return int(status['predictions']) + int(status['skipped_windows']) == windows

        assert probe.wait_until(done, 20), node.output() + str(last_status(diagnostics))
        assert node.interrupt() == 0, node.output()
    status = last_status(diagnostics)
    assert status['backend'] == 'onnxruntime_ahead' and status['images_dropped'] == '0'
    # each window but the first can find its first part done; a slow moment on a loaded machine may miss a few
    predicted = int(status['predictions'])
    assert predicted // 2 <= int(status['windows_encoded_ahead']) <= predicted - 1, status


def test_30hz_camera_gives_10hz_stamped_predictions_of_the_model_size(card, probe):
    predictions = probe.collect(Prediction, '/prom/prediction', DEPTH)
    strips = probe.collect(Image, '/prom/prediction_image', DEPTH)
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', DEPTH)
    stamps = [BASE_NS + round(i * NS / 30) for i in range(75)]  # 2.5 s of a 30 Hz camera
    node, publisher = start(card, probe, **RELIABLE)

    def settled() -> bool:  # every image in, the newest window predicted, and a status counting all of it
        status = last_status(diagnostics) if diagnostics else {}
        return (status.get('images_received') == '75' and len(predictions) >= 5
                and stamp(predictions[-1].header.stamp) >= stamps[-3]
                and status['predictions'] == str(len(predictions)))

    with node:
        publish(publisher, [image(i, s) for i, s in enumerate(stamps)])
        assert probe.wait_until(settled, 20), node.output() + str(last_status(diagnostics) if diagnostics else '')
        assert node.running(), node.output()
        assert node.interrupt() == 0, node.output()
    for msg in predictions:
        inputs = [stamp(t) for t in msg.input_stamps]
        assert len(inputs) == 10 and set(inputs) <= set(stamps)
        # every third camera frame: the grid starts at the first frame received
        assert np.diff(inputs).tolist() == [PERIOD_NS] * 9, 'input frames must be resampled to the frame period'
        assert stamp(msg.header.stamp) == inputs[-1] and msg.header.frame_id == 'camera_optical_frame'
        assert stamp(msg.frame_period) == PERIOD_NS and msg.model_id == card.id
        assert [stamp(f.header.stamp) for f in msg.frames] == [inputs[-1] + (k + 1) * PERIOD_NS for k in range(10)]
        assert all((f.encoding, f.height, f.width, len(f.data)) == ('mono8', 64, 64, 64 * 64) for f in msg.frames)
        assert list(msg.latent_shape) == [4, 8, 8] and len(msg.latent) == 256
        newest = stamps.index(inputs[-1])  # copy-last: every predicted frame is the newest input as converted
        expected = to_model_input(decode_image('mono8', H, W, W, scene(newest).tobytes()), 1, 64, 64)[0]
        got = np.frombuffer(bytes(msg.frames[-1].data), np.uint8).reshape(64, 64)
        assert np.abs(got.astype(int) - np.round(expected * 255)).max() <= 1
    assert stamp(predictions[-1].header.stamp) >= stamps[-3], 'the newest window must be predicted'
    assert strips and (strips[-1].encoding, strips[-1].height) == ('mono8', 2 * 64 + 2)
    status = last_status(diagnostics)
    assert status['model_id'] == card.id and int(status['predictions']) == len(predictions)
    assert int(status['images_received']) == 75 and status['images_dropped'] == '0'
    assert status['images_lost_in_transport'] == '0'   # DDS's own count: reliable, nothing it failed to deliver
    assert float(status['end_to_end_p50_ms']) > 0 and status['ssim_h1'] != 'nan'
    # backend:=auto (the default) timed what the fixture's card vouches for: float32 ONNX Runtime alone
    assert status['backend'] == 'onnxruntime' and status['backend_choice'].startswith('auto chose onnxruntime (p50 ')


def test_a_namespace_moves_images_and_predictions_but_not_diagnostics(card, probe):
    predictions = probe.collect(Prediction, '/robot1/prom/prediction', DEPTH)
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', DEPTH)
    node, publisher = start(card, probe, namespace='/robot1', **RELIABLE)
    with node:
        publish(publisher, [image(i, BASE_NS + i * PERIOD_NS) for i in range(12)])
        newest = BASE_NS + 11 * PERIOD_NS
        assert probe.wait_until(lambda: predictions and stamp(predictions[-1].header.stamp) == newest and diagnostics,
                                15), node.output()
        assert probe.node.count_publishers('/prom/prediction') == 0, 'nothing outside the namespace but /diagnostics'
        assert node.interrupt() == 0


def test_a_best_effort_camera_on_a_reliable_subscription_is_named_with_the_parameter_to_change(card, probe):
    node = NodeProcess('prom_predictor', params={'model': str(card.root / 'card.json'), 'reliability': 'reliable'})
    publisher = probe.publisher(Image, '/camera/image_raw', qos_profile_sensor_data)  # best effort, twice
    probe.publisher(Image, '/camera/image_raw', qos_profile_sensor_data)
    with node:
        said = probe.wait_until(lambda: 'reliability:=best_effort' in node.output() or not node.running(), 30)
        assert said and node.running(), node.output()
        publisher.publish(image(0, BASE_NS))
        assert node.interrupt() == 0
        log = node.output()
    assert log.count('offers incompatible QoS (reliability)') == 1, log


BAD = {
    'encoding': lambda i, s: image(i, s, encoding='yuv422'),
    'step': lambda i, s: image(i, s, step=W - 1),
    'size': lambda i, s: image(i, s, data=scene(i).tobytes()[:-W]),
    'nonfinite': lambda i, s: image(i, s, encoding='32FC1', step=4 * W,
                                    data=np.full((H, W), np.nan, np.float32).tobytes()),
}


def test_each_bad_input_is_dropped_and_counted_while_good_frames_still_predict(card, probe):
    predictions = probe.collect(Prediction, '/prom/prediction')
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    node, publisher = start(card, probe, **RELIABLE)
    with node:
        good = [image(i, BASE_NS + i * PERIOD_NS) for i in range(16)]
        bad = [BAD[kind](i, BASE_NS + i * PERIOD_NS + PERIOD_NS // 2) for i, kind in enumerate(BAD, start=11)]
        publish(publisher, good[:11] + [m for pair in zip(bad, good[11:15], strict=True) for m in pair] + good[15:])
        newest = BASE_NS + 15 * PERIOD_NS
        done = probe.wait_until(lambda: bool(diagnostics) and last_status(diagnostics).get('images_received') == '20'
                                and bool(predictions) and stamp(predictions[-1].header.stamp) == newest, 10)
        assert done and node.running(), node.output()
        status = last_status(diagnostics)
        assert node.interrupt() == 0
        log = node.output()
    assert {k: status[f'dropped_{k}'] for k in BAD} == {k: '1' for k in BAD}, status
    assert status['images_dropped'] == '4' and status['images_accepted'] == '16' and status['buffer_resets'] == '0'
    assert all(f'dropped an image ({k})' in log for k in BAD), log


def compressed_image(i: int, stamp_ns: int, compression: str = 'png') -> CompressedImage:
    from prom_common.image_encoding import encode_compressed

    msg = CompressedImage()
    msg.format, data = encode_compressed(scene(i), 'mono8', compression)
    msg.data = data
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, NS)
    msg.header.frame_id = 'camera_optical_frame'
    return msg


def test_a_compressed_camera_topic_named_as_image_transport_names_it_is_decoded_and_predicted(card, probe):
    """image_transport:=compressed: the node takes CompressedImage on camera/image_raw/compressed (png here, so the
    prediction of the copy-last fixture is exactly the newest frame as the raw path converts it); a message that
    does not decode is dropped and counted, and the node goes on."""
    predictions = probe.collect(Prediction, '/prom/prediction', DEPTH)
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', DEPTH)
    node, publisher = start(card, probe, image_transport='compressed', **RELIABLE)
    with node:
        assert probe.node.count_subscribers('/camera/image_raw') == 0, 'it must not listen to the raw topic too'
        good = [compressed_image(i, BASE_NS + i * PERIOD_NS) for i in range(12)]
        corrupt = compressed_image(5, BASE_NS + 5 * PERIOD_NS + PERIOD_NS // 2, 'jpeg')
        corrupt.data = corrupt.data[:50]                      # a jpeg cut short
        publish(publisher, good[:6] + [corrupt] + good[6:])
        newest = BASE_NS + 11 * PERIOD_NS
        done = probe.wait_until(lambda: bool(diagnostics) and last_status(diagnostics).get('images_received') == '13'
                                and bool(predictions) and stamp(predictions[-1].header.stamp) == newest, 20)
        assert done and node.running(), node.output()
        status = last_status(diagnostics)
        assert node.interrupt() == 0
        log = node.output()
    assert status['dropped_compressed'] == '1' and status['images_accepted'] == '12', status
    assert 'dropped an image (compressed)' in log and 'Traceback' not in log, log
    expected = to_model_input(decode_image('mono8', H, W, W, scene(11).tobytes()), 1, 64, 64)[0]
    got = np.frombuffer(bytes(predictions[-1].frames[-1].data), np.uint8).reshape(64, 64)
    assert np.abs(got.astype(int) - np.round(expected * 255)).max() <= 1


def test_missing_model_fails_at_start_up_with_a_clear_message(tmp_path):
    with NodeProcess('prom_predictor', params={'model': str(tmp_path / 'nowhere' / 'card.json')}) as node:
        assert node.wait(30) == 1
        assert f'[prom_predictor]: no model card at {tmp_path / "nowhere" / "card.json"}' in node.output()
        assert 'Traceback' not in node.output()


def test_a_card_whose_weights_were_swapped_fails_at_start_up(card, tmp_path):
    for rel in card.files:
        (tmp_path / rel).write_bytes(card.path(rel).read_bytes())
    (tmp_path / 'card.json').write_text((card.root / 'card.json').read_text())
    (tmp_path / 'model.onnx').write_bytes((tmp_path / 'model.onnx').read_bytes() + b'\0')
    with NodeProcess('prom_predictor', params={'model': str(tmp_path)}) as node:
        assert node.wait(30) == 1
        assert 'model.onnx does not match the sha256 in its model card' in node.output()
        assert 'Traceback' not in node.output()


def _set(probe, **values) -> list:
    client = probe.node.create_client(SetParameters, '/prom_predictor/set_parameters')
    assert client.wait_for_service(timeout_sec=10)
    kinds = {float: (ParameterType.PARAMETER_DOUBLE, 'double_value'), int: (ParameterType.PARAMETER_INTEGER,
             'integer_value'), str: (ParameterType.PARAMETER_STRING, 'string_value')}
    params = []
    for name, value in values.items():
        kind, attr = kinds[type(value)]
        params.append(Parameter(name=name, value=ParameterValue(type=kind, **{attr: value})))
    future = client.call_async(SetParameters.Request(parameters=params))
    assert probe.wait_until(future.done, 20)
    return future.result().results


def test_run_time_parameters_take_effect_or_are_rejected_with_a_reason(card, probe):
    predictions = probe.collect(Prediction, '/prom/prediction')
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    node, publisher = start(card, probe, **RELIABLE)
    with node:
        assert 'read-only' in _set(probe, model='/elsewhere/card.json')[0].reason
        rejected = _set(probe, max_gap=0.05)[0]
        assert not rejected.successful and "shorter than the model's frame period" in rejected.reason
        assert not _set(probe, threads=0)[0].successful
        no_model = _set(probe, backend='optical_flow')[0]   # no model, other frame settings: only at start-up
        assert not no_model.successful and 'restart the node with backend:=optical_flow' in no_model.reason
        assert _set(probe, threads=1, backend='torch')[0].successful  # the model is reloaded on torch
        counted = probe.wait_until(lambda: bool(diagnostics)
                                   and last_status(diagnostics)['parameters_rejected'] == '4', 5)
        assert counted, 'the four refusals are counted in diagnostics'
        publish(publisher, [image(i, BASE_NS + i * PERIOD_NS) for i in range(12)])
        assert probe.wait_until(lambda: len(predictions) >= 1, 10), node.output()
        assert node.interrupt() == 0
        assert 'inference now on torch with 1 thread(s)' in node.output()


def camera_replay_reason() -> str:
    """Why the camera_replay test cannot run here ('' when it can)."""
    try:
        executable('camera_replay')
        from camera_replay.config import ReplayConfig
    except (FileNotFoundError, ImportError) as e:
        return f'camera_replay is not built: {e}'
    fields = ReplayConfig.__dataclass_fields__
    if not {'source', 'fps', 'wait_for_subscribers'} <= set(fields):
        return 'camera_replay does not take -p source:=<folder> / fps / wait_for_subscribers yet'
    if 'placeholder' in (REPO / 'src' / 'camera_replay' / 'camera_replay' / 'node.py').read_text().lower()[:400]:
        return 'camera_replay node is still the placeholder'
    return ''


@pytest.mark.skipif(bool(camera_replay_reason()), reason=camera_replay_reason() or 'runs')
def test_a_replayed_image_folder_becomes_predictions(card, probe, tmp_path):
    import cv2

    folder = tmp_path / 'video'
    folder.mkdir()
    for i in range(45):
        cv2.imwrite(str(folder / f'frame_{i:05d}.png'), cv2.cvtColor(scene(i), cv2.COLOR_GRAY2BGR))
    predictions = probe.collect(Prediction, '/prom/prediction')
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    with NodeProcess('prom_predictor', params={'model': str(card.root / 'card.json'), **RELIABLE}) as node:
        assert probe.wait_until(lambda: probe.node.count_publishers('/prom/prediction') > 0, 30), node.output()
        replay_params = {'source': str(folder), 'fps': 30.0, 'wait_for_subscribers': 1, 'qos_depth': 50}
        with NodeProcess('camera_replay', params=replay_params) as replay:
            assert replay.wait(30) == 0, replay.output()
        # camera_replay publishes reliably and waits for the node's subscription: every frame arrives
        got_all = probe.wait_until(lambda: len(predictions) >= 1 and diagnostics and int(
            last_status(diagnostics)['images_received']) == 45, 10)
        assert got_all, node.output() + str(last_status(diagnostics) if diagnostics else 'no diagnostics')
        assert node.interrupt() == 0
    for msg in predictions:
        assert np.diff([stamp(t) for t in msg.input_stamps]).tolist() == [PERIOD_NS] * 9
        assert len(msg.frames) == 10 and (msg.frames[0].height, msg.frames[0].width) == (64, 64)


def test_the_shipped_model_is_the_default_and_serves_a_stream(probe):
    shipped = REPO / DEFAULT_MODEL
    if not shipped.is_file():
        pytest.skip(f'{shipped.relative_to(REPO)} is not shipped yet')
    model = load_card(shipped)
    predictions = probe.collect(Prediction, '/prom/prediction')
    node = NodeProcess('prom_predictor')  # model '' = the shipped one
    publisher = probe.publisher(Image, '/camera/image_raw')
    with node:
        assert probe.wait_until(lambda: publisher.get_subscription_count() > 0 or not node.running(), 60)
        assert node.running(), node.output()
        period = round(model.frame_period * NS)
        # a camera keeps streaming: with the default best-effort QoS a frame sent before discovery settles is lost
        deadline, i = time.monotonic() + 30, 0
        while not predictions and time.monotonic() < deadline:
            publisher.publish(image(i, BASE_NS + i * period))
            i += 1
            time.sleep(model.frame_period / 2)
        assert predictions, node.output()
        assert i >= model.n_in, 'a prediction needs a full window of input frames'
        assert node.interrupt() == 0
        assert '[prom_predictor]: backend auto chose ' in node.output()  # the choice and every candidate's timing
    msg = predictions[-1]
    assert msg.model_id == model.id and len(msg.frames) == model.n_out
    assert (msg.frames[0].height, msg.frames[0].width) == (model.height, model.width)
    assert list(msg.latent_shape) == model.latent_shape and len(msg.latent) == int(np.prod(model.latent_shape))


def test_with_sim_time_rates_and_staleness_follow_the_clock_topic(card, probe):
    from rosgraph_msgs.msg import Clock

    diagnostics = probe.collect(DiagnosticArray, '/diagnostics')
    clock = probe.publisher(Clock, '/clock')
    node, publisher = start(card, probe, use_sim_time=True, **RELIABLE)

    def all_in() -> dict[str, str]:  # the first status of sim time that counts every image
        statuses = [last_status([a]) for a in diagnostics if stamp(a.header.stamp) >= BASE_NS
                    and any(s.name == 'prom_predictor: prediction' for s in a.status)]
        return next((s for s in statuses if s['images_received'] == '40'), {})

    with node:
        for i in range(40):  # 10 Hz in simulated time, played 5× faster than real time
            t = BASE_NS + i * PERIOD_NS
            clock.publish(Clock(clock=image(0, t).header.stamp))
            publisher.publish(image(i, t))
            time.sleep(0.02)
        deadline, i = time.monotonic() + 20, 40
        while 'no image for' not in last_status(diagnostics)['_message'] and time.monotonic() < deadline:
            clock.publish(Clock(clock=image(0, BASE_NS + i * PERIOD_NS).header.stamp))  # the clock runs on, no images
            i += 1
            time.sleep(0.02)
        assert 'no image for' in last_status(diagnostics)['_message'], node.output()
        assert i > 40 + 20, 'stale only after input_timeout (2 s) of sim time with no image'
        status = all_in()
        assert status, node.output()
        assert node.interrupt() == 0
    assert 8.0 < float(status['input_rate_hz']) < 12.0, status  # by the sim clock: 10 Hz, not the 50 Hz of real time
    assert last_status(diagnostics)['_level'] == '1'


def test_a_failure_after_inference_is_reported_in_diagnostics_and_the_worker_goes_on(card, monkeypatch):
    """In process (the failure is injected): a filmstrip that raises must not end the inference thread."""
    def broken_filmstrip(*_):
        raise ValueError('no strip today')

    monkeypatch.setattr(node_module, 'filmstrip', broken_filmstrip)
    rclpy.init(args=['--ros-args', '-p', f'model:={card.root / "card.json"}'])  # the default context: ours alone
    try:
        node = node_module.PredictorNode()
        statuses: list[DiagnosticArray] = []
        node.diagnostics_pub = type('Sink', (), {'publish': staticmethod(statuses.append)})()
        frames = np.zeros((1, card.n_in, card.channels, card.height, card.width), np.float32)
        for k in range(2):
            node.core.mailbox.put(Window(frames, [BASE_NS + i * PERIOD_NS for i in range(card.n_in)], 0, card.n_in + k,
                                    time.monotonic()))
            assert Probe.wait_until(lambda n=k + 1: node.core.publish_errors == n, 10)
        assert node._worker.is_alive() and node.core.predictions == 2
        node._publish_diagnostics()
        status = statuses[-1].status[0]
        assert status.level[0] == 2 and 'publishing failing: ValueError: no strip today' in status.message
        assert {kv.key: kv.value for kv in status.values}['publish_errors'] == '2'
        node.destroy_node()
    finally:
        rclpy.try_shutdown()


def test_images_dds_reports_lost_in_transport_are_counted_and_warned_about_in_diagnostics(card):
    """In process (the event is injected as rclpy hands it over): the image subscription's message_lost count."""
    rclpy.init(args=['--ros-args', '-p', f'model:={card.root / "card.json"}'])  # the default context: ours alone
    try:
        node = node_module.PredictorNode()
        statuses: list[DiagnosticArray] = []
        node.diagnostics_pub = type('Sink', (), {'publish': staticmethod(statuses.append)})()
        node._on_image(image(0, BASE_NS))   # an image came: the status speaks of the stream, not of waiting for one
        node._publish_diagnostics()
        assert {kv.key: kv.value for kv in statuses[-1].status[0].values}['images_lost_in_transport'] == '0'
        node._on_lost(SimpleNamespace(total_count=3, total_count_change=3))
        node._publish_diagnostics()
        status = statuses[-1].status[0]
        assert {kv.key: kv.value for kv in status.values}['images_lost_in_transport'] == '3'
        assert status.level[0] == 1 and '3 image(s) lost in transport' in status.message
        node._publish_diagnostics()   # nothing lost since: counted, no longer a warning
        assert 'lost in transport' not in statuses[-1].status[0].message
        node.destroy_node()
    finally:
        rclpy.try_shutdown()
