"""TensorBoard event files: a resumed run's Logger marks where earlier points stop counting."""
import struct

from tensorboardX.proto import event_pb2

from saacjax.logger import Logger


def _events(tb_dir):
    out = []
    for path in sorted(tb_dir.iterdir()):
        data = path.read_bytes()
        i = 0
        while i < len(data):  # TFRecord: u64 length, u32 crc, payload, u32 crc
            (n,) = struct.unpack("<Q", data[i:i + 8])
            out.append(event_pb2.Event.FromString(data[i + 12:i + 12 + n]))
            i += 12 + n + 4
    return out


def test_resume_writes_tensorboards_purge_marker(tmp_path):
    log = Logger(tmp_path, ("tensorboard",))
    for step in (1000, 2000, 3000):
        log.write("train", {"x": float(step)}, step)
    log.close()
    first = _events(tmp_path / "tensorboard")
    assert not any(e.HasField("session_log") for e in first)
    # resumed at 2000: TensorBoard drops the earlier files' points at steps >= 2001; both
    # files stay whole on disk (the second writer, in the same second, must not truncate)
    log = Logger(tmp_path, ("tensorboard",), purge_step=2001)
    log.write("train", {"x": 3.5}, 3000)
    log.close()
    events = _events(tmp_path / "tensorboard")
    starts = [e for e in events if e.HasField("session_log")]
    assert [(e.step, e.session_log.status) for e in starts] == [
        (2001, event_pb2.SessionLog.START)]
    values = sorted((e.step, v.simple_value) for e in events for v in e.summary.value)
    assert values == [(1000, 1000.0), (2000, 2000.0), (3000, 3.5), (3000, 3000.0)]
