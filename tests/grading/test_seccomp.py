"""The sandbox's system-call filter (lib/grading/seccomp.py): the hand-assembled BPF program
refuses what it lists, x32 calls and clones into new namespaces, on the program's own
instructions (run here by a small interpreter of the five it uses) and, where the machine
allows, in a process the kernel of the operating system filters with it."""

from __future__ import annotations

import json
import platform
import struct
import subprocess
import sys

import pytest

from lib.grading.seccomp import refused_calls, seccomp_filter

AUDIT_ARCH = {"x86_64": 0xC000003E, "aarch64": 0xC00000B7}
GETPID = {"x86_64": 39, "aarch64": 172}
CLONE = {"x86_64": 56, "aarch64": 220}
CLONE3 = 435
CLONE_NEWUSER, SIGCHLD = 0x10000000, 17
ALLOW, KILL, EPERM, ENOSYS = 0x7FFF0000, 0x80000000, 0x00050001, 0x00050026


def run_filter(program: bytes, number: int, arch: int, flags: int = 0) -> int:
    """What the filter returns for the call ``number`` of architecture ``arch`` whose first
    argument is ``flags`` (struct seccomp_data: nr, arch, instruction_pointer, args[6])."""
    data = struct.pack("=IIQ6Q", number, arch, 0, flags, 0, 0, 0, 0, 0)
    instructions = [struct.unpack("=HBBI", program[i:i + 8]) for i in range(0, len(program), 8)]
    pc, accumulator = 0, 0
    for _ in range(len(instructions)):  # no loops in classic BPF: every jump is forwards
        code, jump_true, jump_false, k = instructions[pc]
        if code == 0x20:  # BPF_LD | BPF_W | BPF_ABS
            accumulator = struct.unpack_from("=I", data, k)[0]
            pc += 1
        elif code == 0x06:  # BPF_RET | BPF_K
            return k
        else:
            taken = {0x15: accumulator == k, 0x35: accumulator >= k,  # JEQ, JGE
                     0x45: bool(accumulator & k)}[code]  # JSET
            pc += 1 + (jump_true if taken else jump_false)
    raise AssertionError("the program ran off its end")


def test_the_seccomp_program_refuses_what_it_lists():
    program = seccomp_filter("x86_64")
    numbers = set(refused_calls("x86_64").values())
    instructions = [program[i:i + 8] for i in range(0, len(program), 8)]
    compared = {int.from_bytes(i[4:], "little") for i in instructions if i[0] == 0x15}
    assert numbers <= compared  # every refused call is compared against
    assert 39 not in numbers  # getpid stays allowed
    with pytest.raises(ValueError, match="machine must be one of"):
        seccomp_filter("sparc")


@pytest.mark.parametrize("machine", sorted(AUDIT_ARCH))
def test_the_program_answers_each_call_as_it_should(machine):
    program, arch = seccomp_filter(machine), AUDIT_ARCH[machine]
    for name, number in refused_calls(machine).items():
        assert run_filter(program, number, arch) == EPERM, name
    assert run_filter(program, GETPID[machine], arch) == ALLOW
    assert run_filter(program, CLONE[machine], arch, SIGCHLD) == ALLOW  # fork
    assert run_filter(program, CLONE[machine], arch, CLONE_NEWUSER | SIGCHLD) == EPERM
    assert run_filter(program, CLONE3, arch) == ENOSYS
    other = AUDIT_ARCH["aarch64" if machine == "x86_64" else "x86_64"]
    assert run_filter(program, GETPID[machine], other) == KILL
    if machine == "x86_64":  # the x32 ABI: the same calls under other numbers, all refused
        assert run_filter(program, 0x40000000 | GETPID[machine], arch) == EPERM


# A process that installs the filter (as the zygote does, after no-new-privileges) and reports
# what a few calls return: [result, errno]. Only harmless calls: unshare(0) changes nothing,
# kcmp compares a process with itself, pidfd_open opens a descriptor of itself.
FILTERED = r"""
import ctypes, json, os, sys
libc = ctypes.CDLL(None, use_errno=True)
program, calls = bytes.fromhex(sys.argv[1]), json.loads(sys.argv[2])

class Program(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]

def prctl(*args):
    return libc.prctl(*[ctypes.c_ulong(a) for a in (*args, 0, 0, 0, 0)[:5]])

buffer = ctypes.create_string_buffer(program, len(program))
fprog = Program(len(program) // 8, ctypes.cast(buffer, ctypes.c_void_p).value)
assert prctl(38, 1) == 0  # PR_SET_NO_NEW_PRIVS
assert prctl(22, 2, ctypes.addressof(fprog)) == 0  # PR_SET_SECCOMP, SECCOMP_MODE_FILTER

def call(number, args):
    ctypes.set_errno(0)
    result = libc.syscall(ctypes.c_long(number), *[ctypes.c_long(a) for a in args])
    return [result, ctypes.get_errno()]

found = {name: call(number, [os.getpid() if a == "pid" else a for a in args])
         for name, (number, args) in calls.items()}
child = os.fork()  # clone without namespace flags: allowed
if child == 0:
    os._exit(0)
found["fork"] = [os.waitpid(child, 0)[1], 0]
print(json.dumps(found))
"""


@pytest.mark.skipif(sys.platform != "linux" or platform.machine() not in AUDIT_ARCH,
                    reason="the filter is for Linux on x86_64 and aarch64")
def test_the_kernel_applies_the_filter():
    machine = platform.machine()
    numbers = refused_calls(machine)
    calls = {"unshare": (numbers["unshare"], [0]),
             "kcmp": (numbers["kcmp"], ["pid", "pid", 0, 0, 0]),
             "pidfd_open": (numbers["pidfd_open"], ["pid", 0]),
             "getpid": (GETPID[machine], []),
             "clone3": (CLONE3, [0, 0])}
    if machine == "x86_64":
        calls["x32_getpid"] = (0x40000000 | GETPID[machine], [])
    run = subprocess.run([sys.executable, "-c", FILTERED, seccomp_filter().hex(),
                          json.dumps(calls)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    found = json.loads(run.stdout)
    for name in ("unshare", "kcmp", "pidfd_open", "x32_getpid"):
        if name in found:
            assert found[name] == [-1, 1], (name, found[name])  # EPERM
    assert found["getpid"][0] > 0 and found["getpid"][1] == 0
    assert found["clone3"] == [-1, 38]  # ENOSYS: the C library falls back to clone
    assert found["fork"] == [0, 0]
