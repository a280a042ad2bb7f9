"""What robot.launch needs beyond the package's own nodes is installed by the dependency list
(scripts/debian-packages.txt, from which scripts/install-deps.sh installs): the `rosservice call`
that switches RosAria's motors on loads std_srvs/Empty in Python."""
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def debian_packages():
    with open(os.path.join(ROOT, "scripts", "debian-packages.txt")) as f:
        return {line.split("#")[0].strip() for line in f} - {""}


def test_enable_motors_service_type_loads():
    launch = open(os.path.join(ROOT, "launch", "robot.launch")).read()
    assert 'type="rosservice"' in launch and "enable_motors" in launch
    pkgs = debian_packages()
    assert {"python3-rosservice", "python3-std-srvs"} <= pkgs
    # What `rosservice call /RosAria/enable_motors` does first: load the type of the service.
    p = subprocess.run(["/usr/bin/python3", "-c",
                        "import roslib.message; "
                        "assert roslib.message.get_service_class('std_srvs/Empty') is not None"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    assert p.returncode == 0, p.stderr
