"""The system-call filter of a graded kernel: a classic-BPF program, assembled by hand, that
the kernel of the operating system runs on every system call of the sandbox's processes.

It refuses with EPERM the calls a notebook has no use for and that widen the attack surface
of the kernel of the operating system (ptrace, bpf, io_uring, perf events, keyrings, mount,
new namespaces, pidfds, ...: :func:`refused_calls`), every call of x86_64's x32 ABI (whose
numbers would get around the list) and a ``clone`` that asks for a new namespace; it answers
``clone3`` with ENOSYS (the C library then uses ``clone``) and kills a process that makes a
call of another architecture. Real-time scheduling is refused by RLIMIT_RTPRIO = 0 instead
(libzmq sets its threads' ordinary policy with the same calls).

bubblewrap installs it around the sandbox's first process (``bwrap --seccomp FD``,
:class:`lib.grading.isolation.Sandbox`) and the zygote in each kernel it forks
(``prctl(PR_SET_SECCOMP)``, :func:`lib.grading.zygote.drop_privileges`).

>>> program = seccomp_filter("x86_64")
>>> len(program) % 8, len(program) // 8 > 50      # struct sock_filter: 8 bytes per instruction
(0, True)
>>> refused_calls("x86_64")["ptrace"], refused_calls("aarch64")["ptrace"]
(101, 117)
"""

from __future__ import annotations

import platform
import struct

__all__ = ["refused_calls", "seccomp_filter"]

# Numbers of the refused calls, per architecture (x86_64: asm/unistd_64.h; aarch64 uses the
# generic table, asm-generic/unistd.h, which has no mknod, iopl, ioperm, modify_ldt).
_REFUSED_CALLS = {
    # name: (x86_64, aarch64)
    "ptrace": (101, 117), "process_vm_readv": (310, 270), "process_vm_writev": (311, 271),
    "kcmp": (312, 272), "pidfd_open": (434, 434), "pidfd_send_signal": (424, 424),
    "pidfd_getfd": (438, 438),
    "bpf": (321, 280), "perf_event_open": (298, 241), "userfaultfd": (323, 282),
    "io_uring_setup": (425, 425), "io_uring_enter": (426, 426), "io_uring_register": (427, 427),
    "keyctl": (250, 219), "add_key": (248, 217), "request_key": (249, 218),
    "mount": (165, 40), "umount2": (166, 39), "pivot_root": (155, 41), "chroot": (161, 51),
    "move_mount": (429, 429), "open_tree": (428, 428), "fsopen": (430, 430),
    "fsconfig": (431, 431), "fsmount": (432, 432), "fspick": (433, 433),
    "mount_setattr": (442, 442), "unshare": (272, 97), "setns": (308, 268),
    "name_to_handle_at": (303, 264), "open_by_handle_at": (304, 265),
    "lookup_dcookie": (212, 18), "fanotify_init": (300, 262),
    "mknod": (133, None), "mknodat": (259, 33),
    "kexec_load": (246, 104), "kexec_file_load": (320, 294), "reboot": (169, 142),
    "init_module": (175, 105), "finit_module": (313, 273), "delete_module": (176, 106),
    "acct": (163, 89), "swapon": (167, 224), "swapoff": (168, 225), "syslog": (103, 116),
    "quotactl": (179, 60), "quotactl_fd": (443, 443), "vhangup": (153, 58),
    "settimeofday": (164, 170), "clock_settime": (227, 112), "clock_adjtime": (305, 266),
    "adjtimex": (159, 171), "nfsservctl": (180, 42),
    "iopl": (172, None), "ioperm": (173, None), "modify_ldt": (154, None),
    "uselib": (134, None), "ustat": (136, None), "sysfs": (139, None), "_sysctl": (156, None),
}
_ARCHITECTURES = {"x86_64": (0, 0xC000003E), "aarch64": (1, 0xC00000B7)}  # AUDIT_ARCH_*
_X32_BIT = 0x40000000  # x86_64's x32 ABI: the same calls under other numbers
_CLONE = (56, 220)  # clone: allowed, unless its flags ask for a new namespace
_CLONE3 = 435  # clone3 passes its flags in memory a filter cannot read: ENOSYS, and the C
# library falls back to clone
_NAMESPACE_FLAGS = 0x7E020000  # CLONE_NEWNS | NEWCGROUP | NEWUTS | NEWIPC | NEWUSER | NEWPID
# | NEWNET

_LD_ABS_W, _JEQ_K, _JGE_K, _JSET_K, _RET_K = 0x20, 0x15, 0x35, 0x45, 0x06
_RET_ALLOW, _RET_KILL = 0x7FFF0000, 0x80000000
_RET_EPERM, _RET_ENOSYS = 0x00050000 | 1, 0x00050000 | 38  # SECCOMP_RET_ERRNO | errno


def seccomp_filter(machine: str | None = None) -> bytes:
    """The classic-BPF program (``struct sock_filter[]``, what ``bwrap --seccomp FD`` and
    ``prctl(PR_SET_SECCOMP)`` read) that refuses with EPERM :data:`_REFUSED_CALLS`, every call
    of x86_64's x32 ABI (whose numbers would get around the list) and a ``clone`` that asks
    for a new namespace; answers ``clone3`` with ENOSYS (the C library then uses ``clone``);
    and kills a process that makes a call of another architecture. ``machine`` is
    ``platform.machine()`` by default; ValueError for one this table does not cover."""
    machine = machine or platform.machine()
    if machine not in _ARCHITECTURES:
        raise ValueError(f"seccomp_filter: machine must be one of {sorted(_ARCHITECTURES)}, "
                         f"got {machine!r}")
    column, audit_arch = _ARCHITECTURES[machine]
    numbers = sorted({n[column] for n in _REFUSED_CALLS.values() if n[column] is not None})
    program: list = [(_LD_ABS_W, 0, 0, 4),  # seccomp_data.arch
                     (_JEQ_K, 1, 0, audit_arch),
                     (_RET_K, 0, 0, _RET_KILL),
                     (_LD_ABS_W, 0, 0, 0)]  # seccomp_data.nr
    # the jumps to the four exits at the end, filled in once the program's length is known
    jumps = []
    if machine == "x86_64":
        jumps.append((len(program), "deny"))
        program.append([_JGE_K, 0, 0, _X32_BIT])
    jumps.append((len(program), "clone"))
    program.append([_JEQ_K, 0, 0, _CLONE[column]])
    jumps.append((len(program), "enosys"))
    program.append([_JEQ_K, 0, 0, _CLONE3])
    for number in numbers:
        jumps.append((len(program), "deny"))
        program.append([_JEQ_K, 0, 0, number])
    exits = {"allow": len(program)}
    program.append((_RET_K, 0, 0, _RET_ALLOW))
    exits["clone"] = len(program)
    program.append((_LD_ABS_W, 0, 0, 16))  # the low half of seccomp_data.args[0]: the flags
    program.append((_JSET_K, 1, 0, _NAMESPACE_FLAGS))
    program.append((_RET_K, 0, 0, _RET_ALLOW))
    exits["deny"] = len(program)
    program.append((_RET_K, 0, 0, _RET_EPERM))
    exits["enosys"] = len(program)
    program.append((_RET_K, 0, 0, _RET_ENOSYS))
    for index, target in jumps:
        program[index][1] = exits[target] - index - 1
        assert 0 <= program[index][1] < 256
    return b"".join(struct.pack("=HBBI", *instruction) for instruction in program)


def refused_calls(machine: str | None = None) -> dict[str, int]:
    """The calls :func:`seccomp_filter` refuses on ``machine``, by name."""
    column, _ = _ARCHITECTURES[machine or platform.machine()]
    return {name: n[column] for name, n in _REFUSED_CALLS.items() if n[column] is not None}
