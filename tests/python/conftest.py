"""seatpan-service processes for the Python tests, on the loopback DDS config (tests/dds/loopback.xml).

Every test run gets its own Discovery Tag (its pid) and domains outside the integration tests' 50..199,
so concurrent runs never see each other's services.
"""
import os
import signal
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

SERVICE_EXE = os.environ.get("SEATPAN_SERVICE_EXE", "seatpan-service")
LOOPBACK_XML = os.environ.get("SEATPAN_LOOPBACK_XML", str(Path(__file__).parents[1] / "dds" / "loopback.xml"))

# Read by Cyclone when this process creates its first participant, and inherited by the services.
os.environ["CYCLONEDDS_URI"] = "file://" + LOOPBACK_XML
os.environ["SEATPAN_DDS_TAG"] = f"pytest-{os.getpid()}"
os.environ.pop("SEATPAN_DOMAIN", None)

BASE_DOMAIN = 200 + os.getpid() % 10 * 3  # four domains per run: 200..230 (the Tag isolates runs)


class Service:
    def __init__(self, folder, domain, name, extra):
        self.domain = domain
        self.log = folder / f"{name}.log"
        argv = [SERVICE_EXE, "--domain", str(domain), "--store", str(folder / f"{name}.sqlite"),
                "--service-id", f"pytest-{name}", "--workers", "2", *extra]
        with open(self.log, "wb") as log:
            self.process = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=log, stderr=log)
        end = time.monotonic() + 30
        while '"event":"ready"' not in self.log.read_text():
            if self.process.poll() is not None or time.monotonic() > end:
                self.stop()
                raise RuntimeError(f"seatpan-service did not become ready; log:\n{self.log.read_text()}")
            time.sleep(0.05)

    def stop(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


@pytest.fixture(scope="session")
def scratch():
    with tempfile.TemporaryDirectory(prefix="seatpan-pytest-") as d:
        yield Path(d)


@pytest.fixture(scope="session")
def service(scratch):
    """A service that accepts only the coarse mesh, so that a job with another mesh passes the client's
    checks and is refused by the service itself (the service's own message)."""
    s = Service(scratch, BASE_DOMAIN, "main", ["--allowed-mesh", "coarse"])
    yield s
    s.stop()


@pytest.fixture(scope="session")
def slow_service(scratch):
    """A service that pauses 60 s (cancellably) before each job: a wait that is still running when the
    test interrupts it."""
    s = Service(scratch, BASE_DOMAIN + 1, "slow", ["--job-delay", "60", "--grace", "0"])
    yield s
    s.stop()


@pytest.fixture(scope="session")
def secured_service(scratch):
    """A service with a DDS Security profile made for this run by scripts/dds-security (no committed keys)."""
    profile = scratch / "profile"
    script = Path(__file__).parents[2] / "scripts" / "dds-security"
    subprocess.run([str(script), "--days", "2", "--no-rogue", str(profile)], check=True,
                   stdout=subprocess.DEVNULL)
    s = Service(scratch, BASE_DOMAIN + 3, "secured", ["--security", str(profile)])
    s.profile = profile
    yield s
    s.stop()


@pytest.fixture(scope="session")
def empty_domain():
    """A domain with no service on it."""
    return BASE_DOMAIN + 2
