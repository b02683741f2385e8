"""seatpan.optimize / seatpan.study over DDS: a seatpan-service on the domain computes the jobs.

The service has no cancel message today: Ctrl-C stops the waiting here (KeyboardInterrupt) and the
service still finishes the jobs it received; their results are then dropped.
"""
import json
import threading
import time

from . import _jobs, _native
from ._study import finish_study, part_failure
from .errors import NoService, Timeout, raise_for_answer

DEFAULT_SERVICE_TIMEOUT_S = 5.0

# Fields of an answer that mean something only when its status is OK.
_ANSWER_KEYS = ("status", "message", "cached", "request_id", "service_id", "service_version")


def _trim(answer):
    return answer if answer["status"] == "OK" else {k: answer[k] for k in _ANSWER_KEYS if k in answer}


def _note_abandoned(error, request_ids):
    if hasattr(error, "add_note"):  # Python 3.11+
        error.add_note(
            f"seatpan: stopped waiting for {len(request_ids)} request(s); the service has no cancel "
            "message, so it still computes them and their results are dropped"
        )


class Client:
    """One DDS participant on `domain` (None: $SEATPAN_DOMAIN, else the domain of CYCLONEDDS_URI).
    Keep one per process and domain: discovery costs about a second per new participant.
    `security`: a DDS Security profile directory (scripts/dds-security; None: $SEATPAN_SECURITY, else
    unsecured) and `identity` its identity (None: $SEATPAN_IDENTITY, else "client")."""

    def __init__(self, domain=None, client_id=None, security=None, identity=None):
        self._link = _native.ServiceLink(domain, client_id or "", security, identity)

    @property
    def domain(self):
        return self._link.domain

    @property
    def client_id(self):
        return self._link.client_id

    def _wait_for_service(self, service_timeout):
        if not self._link.wait_for_service(float(service_timeout)):
            where = "the default domain" if self.domain is None else f"DDS domain {self.domain}"
            raise NoService(
                f"no seatpan-service matched on {where} within {service_timeout:g} s; nothing was sent "
                "(is one running with the same CYCLONEDDS_URI and SEATPAN_DDS_TAG?)"
            )

    def optimize(self, job=None, /, *, progress=None, timeout=None, service_timeout=DEFAULT_SERVICE_TIMEOUT_S,
                 **fields):
        """Sends one job to the service and returns its result dict (see seatpan.optimize)."""
        text, canonical = _jobs.checked(_jobs.merge(job, fields))
        self._wait_for_service(service_timeout)
        request_id = self._link.publish(text)
        try:
            reply = self._link.await_any([request_id], timeout, progress)
        except KeyboardInterrupt as e:
            _note_abandoned(e, [request_id])
            raise
        if reply is None:
            raise Timeout(f"no answer to request '{request_id}' within {timeout:g} s", request_id=request_id)
        answer = _trim(json.loads(reply))
        answer["job"] = canonical
        return raise_for_answer(answer)

    def study(self, jobs, *, progress=None, timeout=None, service_timeout=DEFAULT_SERVICE_TIMEOUT_S,
              as_frame=False):
        """Sends every job at once and waits for all (see seatpan.study)."""
        checked = _jobs.checked_all(jobs)  # all valid before anything is sent
        start = time.monotonic()
        self._wait_for_service(service_timeout)
        part_of = {}
        for i, (text, _) in enumerate(checked):
            part_of[self._link.publish(text)] = i
        report = None
        if progress is not None:
            def report(p):
                progress({**p, "part": part_of[p["request_id"]]})
        end = None if timeout is None else start + timeout
        answers = {}
        waiting = set(part_of)
        try:
            while waiting:
                left = None if end is None else max(0.0, end - time.monotonic())
                reply = self._link.await_any(sorted(waiting), left, report)
                if reply is None:
                    break
                answer = _trim(json.loads(reply))
                waiting.discard(answer["request_id"])
                answers[part_of[answer["request_id"]]] = answer
        except KeyboardInterrupt as e:
            _note_abandoned(e, waiting)
            raise
        parts = []
        for request_id, i in part_of.items():
            answer = answers.get(i)
            if answer is None:
                answer = part_failure("TIMEOUT", f"no answer within {timeout:g} s (the caller's timeout)")
                answer["request_id"] = request_id
            answer.update(part=i, job=checked[i][1])
            parts.append(answer)
        parts.sort(key=lambda p: p["part"])
        return finish_study(parts, time.monotonic() - start, as_frame)


_default_clients = {}
_default_lock = threading.Lock()


def default_client(domain=None):
    """The Client this process uses for seatpan.optimize / seatpan.study on `domain` (made once)."""
    with _default_lock:
        if domain not in _default_clients:
            _default_clients[domain] = Client(domain)
        return _default_clients[domain]
