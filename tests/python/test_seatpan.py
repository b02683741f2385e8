"""The seatpan Python package against the real seatpan-service over loopback DDS, and in-process."""
import os
import signal
import threading
import time

import pytest

import seatpan

# lumped7: the cheap reference model; 60 frequency points keep each evaluation short.
JOB = {"model": "lumped7", "range_deg": [0, 40], "weights": [1, 1], "excitation": {"points": 60}}


def job(**changes):
    return {**JOB, **changes}


def test_optimize_over_dds_equals_the_same_job_in_process(service):
    remote = seatpan.optimize(job(), domain=service.domain)
    here = seatpan.local.optimize(**job())
    assert remote["status"] == "OK" and here["status"] == "OK"
    # The same code on the same inputs: identical to far below any physical meaning.
    assert remote["optimal_angle_deg"] == pytest.approx(here["optimal_angle_deg"], abs=1e-12)
    assert remote["objective"] == pytest.approx(here["objective"], abs=1e-12)
    assert len(remote["evaluations"]) == len(here["evaluations"]) > 0
    assert remote["request_id"] and remote["service_id"] == "pytest-main"
    assert remote["job"] == here["job"] and remote["job"]["model"] == "lumped7"


def test_keywords_override_the_job_dict(service):
    r = seatpan.optimize(job(), domain=service.domain, range_deg=[5, 30])
    assert r["job"]["range_deg"] == [5, 30]
    assert 5 <= r["optimal_angle_deg"] <= 30


def test_progress_over_dds_reaches_the_callback(service):
    updates = []
    # A range no other test asks for: computed by the service, not answered from its store.
    r = seatpan.optimize(job(range_deg=[2, 37]), domain=service.domain, progress=updates.append)
    assert r["cached"] is False
    assert updates, "no progress update arrived"
    for u in updates:
        assert set(u) >= {"evaluations", "max_evaluations", "best_angle_deg", "best_objective", "phase"}
        assert u["request_id"] == r["request_id"]
        assert 0 <= u["evaluations"] <= u["max_evaluations"]


def test_progress_in_process_follows_the_evaluations():
    updates = []
    r = seatpan.local.optimize(job(range_deg=[3, 33]), progress=updates.append)
    assert updates
    assert [u["evaluations"] for u in updates] == sorted(u["evaluations"] for u in updates)
    assert updates[-1]["evaluations"] <= len(r["evaluations"])
    assert all(3 <= u["best_angle_deg"] <= 33 for u in updates if u["evaluations"] > 0)


def test_study_of_three_jobs_answers_three_parts(service):
    jobs = [job(occupant=o) for o in ("f05", "m50", "m95")]
    updates = []
    s = seatpan.study(jobs, domain=service.domain, progress=updates.append)
    assert s["summary"]["parts"] == 3 and s["summary"]["ok"] == 3 and s["summary"]["failed"] == 0
    assert [p["part"] for p in s["parts"]] == [0, 1, 2]
    assert [p["job"]["occupant"] for p in s["parts"]] == ["f05", "m50", "m95"]
    assert len({p["request_id"] for p in s["parts"]}) == 3
    assert {u["part"] for u in updates} <= {0, 1, 2}
    # Each part is the same job computed here.
    here = seatpan.local.study(jobs)
    assert here["summary"]["ok"] == 3
    for remote, local in zip(s["parts"], here["parts"]):
        assert remote["optimal_angle_deg"] == pytest.approx(local["optimal_angle_deg"], abs=1e-12)
        assert remote["objective"] == pytest.approx(local["objective"], abs=1e-12)
    angles = [p["optimal_angle_deg"] for p in s["parts"]]
    assert s["summary"]["optimal_angle_min_deg"] == min(angles)
    assert s["summary"]["optimal_angle_max_deg"] == max(angles)


def test_study_reports_a_part_the_service_refused(service):
    s = seatpan.study([job(), job(model="fe", mesh="fine")], domain=service.domain)
    assert [p["status"] for p in s["parts"]] == ["OK", "INVALID_REQUEST"]
    assert s["summary"]["failed"] == 1 and s["summary"]["statuses"] == {"OK": 1, "INVALID_REQUEST": 1}
    assert "--allowed-mesh" in s["parts"][1]["message"]


def test_invalid_request_carries_the_services_message(service):
    # Valid for the job layer, refused by this service's policy (--allowed-mesh coarse).
    with pytest.raises(seatpan.InvalidRequest) as e:
        seatpan.optimize(job(model="fe", mesh="default"), domain=service.domain)
    assert "invalid field 'mesh'" in str(e.value) and "--allowed-mesh" in str(e.value)
    assert e.value.status == "INVALID_REQUEST" and e.value.request_id
    assert isinstance(e.value, ValueError)


def test_invalid_job_is_refused_before_anything_is_sent(empty_domain):
    # No service on this domain: the error comes from the job check, not from a NoService wait.
    start = time.monotonic()
    with pytest.raises(seatpan.InvalidRequest, match="unknown field 'colour'"):
        seatpan.optimize(job(colour="red"), domain=empty_domain, service_timeout=30)
    assert time.monotonic() - start < 30
    with pytest.raises(seatpan.InvalidRequest, match="range_deg"):
        seatpan.local.optimize(job(range_deg=[30, 10]))
    with pytest.raises(seatpan.InvalidRequest, match="not representable as JSON"):
        seatpan.local.optimize(job(xtol_deg=float("nan")))
    with pytest.raises(seatpan.InvalidRequest, match="part 1: unknown field 'speed'"):
        seatpan.study([job(), job(speed=3)], domain=empty_domain, service_timeout=30)


def test_no_service_raises_within_the_stated_time(empty_domain):
    start = time.monotonic()
    with pytest.raises(seatpan.NoService, match="within 1.5 s"):
        seatpan.optimize(job(), domain=empty_domain, service_timeout=1.5)
    elapsed = time.monotonic() - start
    assert 1.5 <= elapsed < 1.5 + 20  # it waited the stated time, and did not hang


def test_secured_client_is_answered_by_a_secured_service(secured_service):
    client = seatpan.Client(secured_service.domain, security=str(secured_service.profile))
    r = client.optimize(job())
    assert r["status"] == "OK" and r["service_id"] == "pytest-secured"
    assert r["optimal_angle_deg"] == pytest.approx(seatpan.local.optimize(**job())["optimal_angle_deg"], abs=1e-12)
    # One security configuration per domain and process: an unsecured client there is refused clearly.
    with pytest.raises(ValueError, match="already in use in this process"):
        seatpan.Client(secured_service.domain)
    with pytest.raises(ValueError, match="nobody_cert.pem"):
        seatpan.Client(secured_service.domain, security=str(secured_service.profile), identity="nobody")


def test_timeout_when_the_answer_does_not_come(slow_service):
    with pytest.raises(seatpan.Timeout, match="no answer"):
        seatpan.optimize(job(range_deg=[1, 39]), domain=slow_service.domain, timeout=1.0)


def test_ctrl_c_stops_waiting_for_the_service(slow_service):
    # SIGINT from another thread while the main thread waits (the service pauses 60 s per job). The
    # service is matched first, so that the signal falls into the wait for the answer.
    seatpan.default_client(slow_service.domain)._wait_for_service(30)
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            seatpan.optimize(job(range_deg=[4, 36]), domain=slow_service.domain, service_timeout=30)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 30


def test_interrupt_cancels_the_job_in_process():
    # KeyboardInterrupt raised in the callback: the solver is cancelled at its next check, no further
    # callbacks are made, and the interrupt reaches the caller.
    calls = []

    def interrupt(p):
        calls.append(p)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        seatpan.local.optimize(job(), progress=interrupt)
    assert len(calls) == 1
    assert seatpan.local.optimize(job())["status"] == "OK"  # the module is usable afterwards


def test_an_exception_in_the_callback_reaches_the_caller():
    def broken(p):
        raise RuntimeError("callback broke")

    with pytest.raises(RuntimeError, match="callback broke"):
        seatpan.local.optimize(job(), progress=broken)


def test_frames(service):
    pd = pytest.importorskip("pandas")
    r = seatpan.local.optimize(**job())
    f = seatpan.result_frame(r)
    assert isinstance(f, pd.DataFrame)
    assert list(f.columns) == ["angle_deg", "objective", "stht_peak", "disc_pressure_max_mpa"]
    assert len(f) == len(r["evaluations"])
    assert f["objective"].min() == pytest.approx(r["objective"], abs=1e-12)
    s = seatpan.study([job(occupant=o) for o in ("f05", "m95")], domain=service.domain, as_frame=True)
    assert list(s.index) == [0, 1] and list(s["occupant"]) == ["f05", "m95"]
    assert list(s["status"]) == ["OK", "OK"]
    assert s.attrs["summary"]["parts"] == 2
    assert (s["optimal_angle_deg"] >= 0).all() and (s["optimal_angle_deg"] <= 40).all()
