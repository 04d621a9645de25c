"""ctest check of the Debian package: `cpack -G DEB` makes libunicycle-control-dev_<version>_all.deb
with Depends: libeigen3-dev (>= 3.4); unpacked with `dpkg-deb -x`, it holds the headers, the CMake
config, the .pc and the copyright file, and a consumer builds and runs against it with
find_package alone; lintian (when installed) reports nothing at any level but the ones listed
below with their reasons.

usage: check_deb.py BUILD_DIR SOURCE_DIR WORK_DIR VERSION CXX GENERATOR
"""
import glob
import os
import shutil
import subprocess
import sys

from checklib import check, failures

# Findings we accept, with why (none at present).
EXPLAINED = {}


def sh(*args, **kw):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=600, **kw)


def main():
    build, source, work, version, cxx, generator = sys.argv[1:7]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    r = sh("cpack", "-G", "DEB", "--config", os.path.join(build, "CPackConfig.cmake"), "-B", work)
    check(r.returncode == 0, f"cpack failed: {r.stdout[-500:]} {r.stderr[-500:]}")
    deb = os.path.join(work, f"libunicycle-control-dev_{version}_all.deb")
    check(os.path.exists(deb), f"no {deb}: {glob.glob(os.path.join(work, '*'))}")
    if failures:
        return 1
    info = sh("dpkg-deb", "-f", deb, "Package", "Architecture", "Depends").stdout
    check("Package: libunicycle-control-dev" in info, f"control: {info}")
    check("Architecture: all" in info, f"control: {info}")
    check("Depends: libeigen3-dev (>= 3.4)" in info, f"control: {info}")
    root = os.path.join(work, "root")
    check(sh("dpkg-deb", "-x", deb, root).returncode == 0, "dpkg-deb -x failed")
    for path in ("usr/include/unicycle_control/unicycle_control.hpp",
                 "usr/share/cmake/unicycle_control/unicycle_controlConfig.cmake",
                 "usr/share/cmake/unicycle_control/unicycle_controlConfigVersion.cmake",
                 "usr/share/pkgconfig/unicycle_control.pc",
                 "usr/share/doc/libunicycle-control-dev/copyright",
                 "usr/share/doc/libunicycle-control-dev/changelog.gz"):
        check(os.path.exists(os.path.join(root, path)), f"the package has no /{path}")
    consumer = sh("ctest", "--build-and-test", os.path.join(source, "tests", "consumer"),
                  os.path.join(work, "consumer"), "--build-generator", generator,
                  "--build-options", f"-DCMAKE_PREFIX_PATH={root}/usr", f"-DCMAKE_CXX_COMPILER={cxx}",
                  "-DCMAKE_BUILD_TYPE=Release", "--test-command", "consumer")
    check(consumer.returncode == 0 and "parked with 1 switch" in consumer.stdout,
          f"consumer against the package: {consumer.stdout[-800:]}")
    if shutil.which("lintian"):
        lint = sh("lintian", "-I", "--pedantic", deb)
        findings = [line for line in lint.stdout.splitlines() if line[:2] in ("E:", "W:", "I:", "P:")]
        for line in findings:
            tag = line.split(": ")[2].split()[0] if line.count(": ") >= 2 else line
            check(tag in EXPLAINED, f"lintian: {line}")
        print(f"lintian: {len(findings)} findings")
    else:
        print("lintian not installed: package checked without it")
    if failures:
        print(f"{len(failures)} failed")
        return 1
    print("all package checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
