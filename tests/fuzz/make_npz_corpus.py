#!/usr/bin/python3
"""Writes the .npz fuzz corpus and the numpy reference data of the npy/npz tests.

Run it with Debian's python3, which has numpy (the python3 first on PATH may
be a pyenv interpreter without it):

    /usr/bin/python3 tests/fuzz/make_npz_corpus.py

It (re)writes, relative to the repository's tests/ folder:

  fuzz/corpus/npz/good_*.npz   valid datasets written by np.savez / np.savez_compressed
                               (the fuzzer's seeds; every one must load)
  fuzz/bad/npz/*.npz           one defect each, named for it; every one must be rejected
  fuzz/bad/npz_reasons.tsv     file, expected pidail::ErrorKind, a fragment of the message
  fixtures/npz/good_expected.json
                               what np.load reads back from each good file, converted to
                               pidail's column types by numpy (the npz tests compare
                               against this, not against pidail's own output)
  fixtures/npz/npy_reference.json
                               .npy headers and element bytes produced by numpy, for the
                               npy tests

The output is deterministic: zip member times are pinned to 1980-01-01, so
running the script again rewrites identical files (given the same numpy and zlib).
"""

import io
import itertools
import json
import os
import struct
import sys
import time
import zipfile
import zlib
from contextlib import contextmanager

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.dirname(HERE)
CORPUS = os.path.join(HERE, "corpus", "npz")
BAD = os.path.join(HERE, "bad", "npz")
REASONS = os.path.join(HERE, "bad", "npz_reasons.tsv")
FIXTURES = os.path.join(TESTS, "fixtures", "npz")

DOS_TIME = 0
DOS_DATE = (0 << 9) | (1 << 5) | 1  # 1980-01-01
ZIP_EPOCH = 315532800  # 1980-01-01T00:00:00Z


# ---- deterministic numpy archives ----------------------------------------------


class _FixedClock:
    """Stands in for the `time` module inside zipfile while numpy writes, so the
    member time stamps (taken from time.localtime(time.time())) are fixed."""

    @staticmethod
    def time():
        return ZIP_EPOCH

    @staticmethod
    def localtime(secs=None):
        return time.gmtime(ZIP_EPOCH if secs is None else secs)

    def __getattr__(self, name):
        return getattr(time, name)


@contextmanager
def fixed_zip_clock():
    saved = zipfile.time
    zipfile.time = _FixedClock()
    try:
        yield
    finally:
        zipfile.time = saved


def numpy_savez(path, arrays, compressed=False):
    """np.savez / np.savez_compressed, byte for byte, with pinned time stamps."""
    with fixed_zip_clock(), open(path, "wb") as f:
        (np.savez_compressed if compressed else np.savez)(f, **arrays)


def npy(array, version=None):
    """The .npy bytes numpy writes for `array`."""
    buf = io.BytesIO()
    np.lib.format.write_array(buf, np.asanyarray(array), version=version, allow_pickle=True)
    return buf.getvalue()


def npy_header(descr, shape, fortran=False, version=(1, 0)):
    """A header as numpy writes it (without data)."""
    buf = io.BytesIO()
    d = {"descr": descr, "fortran_order": fortran, "shape": tuple(shape)}
    if version == (1, 0):
        np.lib.format.write_array_header_1_0(buf, d)
    elif version == (2, 0):
        np.lib.format.write_array_header_2_0(buf, d)
    else:
        np.lib.format._write_array_header(buf, d, version)  # the only writer of 3.0 headers
    return buf.getvalue()


def npy_with_text(text, version=(1, 0), data=b""):
    """A .npy member whose header text is `text` (padded numpy-style to 64 bytes)."""
    prefix = 10 if version[0] == 1 else 12
    raw = text.encode("latin1")
    hlen = len(raw) + 1
    hlen += (64 - (prefix + hlen) % 64) % 64
    raw = raw + b" " * (hlen - 1 - len(raw)) + b"\n"
    fmt = "<H" if version[0] == 1 else "<I"
    return b"\x93NUMPY" + bytes(version) + struct.pack(fmt, hlen) + raw + data


# ---- a small ZIP writer, for archives zipfile cannot make ------------------------


def deflate(data):
    c = zlib.compressobj(9, zlib.DEFLATED, -15)
    return c.compress(data) + c.flush()


class _PkwareCipher:
    """Traditional PKWARE ("ZipCrypto") encryption, APPNOTE 6.1."""

    def __init__(self, password):
        self.k = [0x12345678, 0x23456789, 0x34567890]
        for c in password:
            self._update(c)

    @staticmethod
    def _crc(crc, byte):
        return zlib.crc32(bytes([byte]), crc ^ 0xFFFFFFFF) ^ 0xFFFFFFFF

    def _update(self, byte):
        k = self.k
        k[0] = self._crc(k[0], byte)
        k[1] = ((k[1] + (k[0] & 0xFF)) * 134775813 + 1) & 0xFFFFFFFF
        k[2] = self._crc(k[2], k[1] >> 24)

    def encrypt(self, data):
        out = bytearray()
        for p in data:
            t = (self.k[2] | 2) & 0xFFFF
            out.append(p ^ (((t * (t ^ 1)) >> 8) & 0xFF))
            self._update(p)
        return bytes(out)


def raw_zip(members):
    """A ZIP archive from members given as dicts:
    name, data (the uncompressed member bytes), method ('store' or 'deflate'),
    and optionally claim_size (the uncompressed size to record instead of the
    real one), zip64 (record sizes in zip64 extra fields), password (encrypt
    with traditional PKWARE encryption)."""
    out = bytearray()
    central = bytearray()
    for m in members:
        name = m["name"].encode()
        data = m["data"]
        crc = zlib.crc32(data)
        method = {"store": 0, "deflate": 8}[m.get("method", "deflate")]
        payload = data if method == 0 else deflate(data)
        flags = 0
        if "password" in m:
            cipher = _PkwareCipher(m["password"])
            header = bytes(range(11)) + bytes([crc >> 24])
            payload = cipher.encrypt(header + payload)
            flags |= 1
        usize = m.get("claim_size", len(data))
        csize = len(payload)
        version = 20
        extra = b""
        usize32, csize32 = usize, csize
        if m.get("zip64"):
            version = 45
            extra = struct.pack("<HHQQ", 1, 16, usize, csize)
            usize32 = csize32 = 0xFFFFFFFF
        offset = len(out)
        out += struct.pack("<IHHHHHIIIHH", 0x04034B50, version, flags, method, DOS_TIME, DOS_DATE,
                           crc, csize32, usize32, len(name), len(extra))
        out += name + extra + payload
        central += struct.pack("<IHHHHHHIIIHHHHHII", 0x02014B50, 0x0300 | version, version, flags,
                               method, DOS_TIME, DOS_DATE, crc, csize32, usize32, len(name),
                               len(extra), 0, 0, 0, 0o100644 << 16, offset)
        central += name + extra
    cd_offset = len(out)
    out += central
    out += struct.pack("<IHHHHIIH", 0x06054B50, 0, 0, len(members), len(members), len(central),
                       cd_offset, 0)
    return bytes(out)


# ---- datasets ----------------------------------------------------------------------

ORDER = ["format_version", "action_count", "obs", "next_obs", "actions", "rewards", "terminated",
         "truncated", "episode", "step", "demonstrator", "deviated"]


def dataset(kind="discrete", n_eps=(3, 2), obs_dim=3, action_dim=2, deviated=True,
            demonstrator=True, seed=1):
    """A valid dataset as a dict of arrays in pidail's documented dtypes."""
    rng = np.random.default_rng(seed)
    n = sum(n_eps)
    episode = np.concatenate([np.full(t, e, np.int64) for e, t in enumerate(n_eps)]) if n else \
        np.zeros(0, np.int64)
    step = np.concatenate([np.arange(t, dtype=np.int64) for t in n_eps]) if n else np.zeros(0, np.int64)
    terminated = np.zeros(n, np.bool_)
    truncated = np.zeros(n, np.bool_)
    ends = np.cumsum(n_eps) - 1
    for i, e in enumerate(ends):
        (terminated if i % 2 == 0 else truncated)[e] = True
    obs = rng.normal(size=(n, obs_dim)).astype(np.float32)
    next_obs = rng.normal(size=(n, obs_dim)).astype(np.float32)
    a = {
        "format_version": np.int32(1),
        "action_count": np.int32(3 if kind == "discrete" else 0),
        "obs": obs,
        "next_obs": next_obs,
        "actions": (rng.integers(0, 3, size=n).astype(np.int32) if kind == "discrete"
                    else rng.uniform(-1, 1, size=(n, action_dim)).astype(np.float32)),
        "rewards": rng.normal(size=n).astype(np.float32),
        "terminated": terminated,
        "truncated": truncated,
        "episode": episode,
        "step": step,
    }
    if demonstrator:
        a["demonstrator"] = (episode % 2).astype(np.int32)
    if deviated:
        a["deviated"] = (np.arange(n) % 3 == 1)
    return a


def ordered(arrays):
    keys = [k for k in ORDER if k in arrays] + [k for k in arrays if k not in ORDER]
    return {k: arrays[k] for k in keys}


def members_of(arrays, method="deflate", raw=None, overrides=None):
    """raw_zip members for `arrays`; `raw` maps keys to ready .npy bytes,
    `overrides` maps keys to extra member fields."""
    raw = raw or {}
    overrides = overrides or {}
    out = []
    for k, v in ordered({**arrays, **raw}).items():
        m = {"name": k + ".npy", "data": raw[k] if k in raw else npy(v), "method": method}
        m.update(overrides.get(k, {}))
        out.append(m)
    return out


def without(arrays, key):
    return {k: v for k, v in arrays.items() if k != key}


def replaced(arrays, **changes):
    out = dict(arrays)
    out.update(changes)
    return out


def with_value(arrays, key, index, value, dtype=None):
    a = np.array(arrays[key], dtype=dtype if dtype is not None else arrays[key].dtype)
    a[index] = value
    return replaced(arrays, **{key: a})


# ---- good seeds ----------------------------------------------------------------------


def good_files():
    """name -> (writer, arrays); the writer makes the file."""
    d = dataset()
    c = dataset("continuous", seed=2)
    files = {}

    def savez(name, arrays, compressed=False):
        files[name] = (lambda p, a=arrays: numpy_savez(p, ordered(a), compressed), arrays)

    savez("good_discrete_savez.npz", d)
    savez("good_discrete_savez_compressed.npz", without(d, "deviated"), compressed=True)
    savez("good_discrete_minimal.npz", without(without(dataset(seed=3), "deviated"), "demonstrator"))
    savez("good_continuous_savez.npz", c)
    savez("good_continuous_compressed_minimal.npz",
          without(without(dataset("continuous", seed=4), "deviated"), "demonstrator"), compressed=True)

    # What np.savez gives for plain Python/numpy defaults: float64 observations
    # and rewards, int64 actions and scalars.
    rng = np.random.default_rng(5)
    defaults = dict(dataset(seed=5))
    defaults.update(format_version=np.array(1), action_count=np.array(3),
                    obs=rng.normal(size=(5, 3)) * 100, next_obs=rng.normal(size=(5, 3)) / 7,
                    actions=np.array([0, 2, 1, 1, 0]), rewards=rng.normal(size=5) * 1e-3,
                    demonstrator=np.array([0, 0, 0, 4, 4]))
    defaults["obs"][0, 0] = 3.4028234663852886e38  # float32's largest value, as a float64
    defaults["obs"][0, 1] = 1e-45  # rounds to the smallest float32 subnormal
    savez("good_float64_obs_int64_actions.npz", defaults)

    fortran = dict(dataset("continuous", seed=6, obs_dim=4, action_dim=3))
    for k in ("obs", "next_obs", "actions"):
        fortran[k] = np.asfortranarray(fortran[k])
    savez("good_fortran_order.npz", fortran)

    big = dict(dataset(seed=7))
    for k, dt in (("format_version", ">i4"), ("action_count", ">i2"), ("obs", ">f4"),
                  ("next_obs", ">f8"), ("actions", ">i8"), ("rewards", ">f8"), ("episode", ">i8"),
                  ("step", ">u4"), ("demonstrator", ">i4"), ("terminated", ">u2"),
                  ("deviated", ">i2")):
        big[k] = big[k].astype(dt)
    savez("good_big_endian.npz", big)
    bigc = dict(dataset("continuous", seed=8))
    for k, dt in (("obs", ">f8"), ("next_obs", ">f4"), ("actions", ">f8"), ("rewards", ">f4"),
                  ("episode", ">i8"), ("step", ">i8")):
        bigc[k] = bigc[k].astype(dt)
    savez("good_big_endian_continuous_compressed.npz", bigc, compressed=True)

    savez("good_empty_discrete.npz", dataset(n_eps=()))
    savez("good_empty_continuous_compressed.npz",
          without(dataset("continuous", n_eps=()), "deviated"), compressed=True)

    mixed = dict(dataset(seed=9))
    mixed.update(obs=np.array([[1, -2, 3], [4, 5, -6], [7, 8, 9], [-10, 11, 12], [13, 14, 15]],
                              np.int16),
                 next_obs=np.array([[0, 1, 1], [1, 0, 0], [1, 1, 1], [0, 0, 0], [1, 0, 1]], np.bool_),
                 actions=np.array([2, 0, 1, 2, 0], np.uint8), rewards=np.array([1, -2, 3, 0, 5], np.int32),
                 terminated=mixed["terminated"].astype(np.int8),
                 truncated=mixed["truncated"].astype(np.uint64),
                 episode=mixed["episode"].astype(np.int16), step=mixed["step"].astype(np.uint32),
                 demonstrator=np.array([7, 7, 7, 65535, 65535], np.uint16),
                 deviated=mixed["deviated"].astype(np.int32))
    savez("good_mixed_integer_dtypes.npz", mixed)

    # Pruned data: steps with gaps, sparse and large episode ids, extreme floats.
    gaps = dict(dataset(seed=10))
    gaps.update(episode=np.array([0, 0, 0, 7, 2 ** 40], np.int64),
                step=np.array([0, 2, 9, 5, 0], np.int64),
                terminated=np.array([0, 0, 1, 0, 0], np.bool_),
                truncated=np.array([0, 0, 0, 1, 1], np.bool_))
    gaps["obs"][0] = [np.finfo(np.float32).max, -0.0, np.finfo(np.float32).smallest_subnormal]
    gaps["obs"][1] = [-np.finfo(np.float32).max, np.finfo(np.float32).tiny, 1.0]
    savez("good_step_gaps_extreme_values.npz", gaps)

    # Arrays numpy would write with .npy version 2.0 and 3.0 headers (numpy
    # picks them only for huge or non-latin1 headers, so they are asked for
    # explicitly), plus members pidail ignores, even of dtypes it cannot read.
    v23 = dataset(seed=11)
    raw = {k: npy(v, version=(2, 0) if i % 2 == 0 else (3, 0)) for i, (k, v) in enumerate(v23.items())}

    def write_v23(path):
        with open(path, "wb") as f:
            f.write(raw_zip(members_of({}, method="store", raw=raw)))

    files["good_npy_versions_2_and_3.npz"] = (write_v23, v23)
    extra = dict(dataset(seed=12))
    savez("good_extra_members.npz",
          {**extra, "notes": np.array(["clean", "noisy"]), "seeds": np.arange(4, dtype=np.complex64)})
    return files


def expected_values(path):
    """What numpy itself reads from `path`, converted to pidail's column types."""
    z = np.load(path)
    n = int(z["obs"].shape[0])
    action_count = int(z["action_count"])
    discrete = action_count > 0

    def floats(a):
        return [float(x) for x in np.asarray(a, dtype=np.float32).ravel(order="C")]

    def ints(a):
        return [int(x) for x in np.asarray(a).ravel()]

    e = {
        "size": n,
        "obs_dim": int(z["obs"].shape[1]),
        "discrete": discrete,
        "action_count": action_count,
        "action_dim": 1 if discrete else int(z["actions"].shape[1]),
        "episode_count": len(set(ints(z["episode"]))),
        "has_deviated": "deviated" in z.files,
        "obs": floats(z["obs"]),
        "next_obs": floats(z["next_obs"]),
        "actions": ints(z["actions"]) if discrete else floats(z["actions"]),
        "rewards": floats(z["rewards"]),
        "terminated": ints(z["terminated"]),
        "truncated": ints(z["truncated"]),
        "episode": ints(z["episode"]),
        "step": ints(z["step"]),
        "demonstrator": ints(z["demonstrator"]) if "demonstrator" in z.files else [0] * n,
        "deviated": ints(z["deviated"]) if "deviated" in z.files else [],
    }
    z.close()
    return e


# ---- bad files -------------------------------------------------------------------------


def bad_files(good_bytes):
    """name -> (bytes, ErrorKind name, message fragment)."""
    d = dataset()
    c = dataset("continuous", seed=2)
    out = {}

    def add(name, data, fragment, kind="format"):
        assert name not in out, name
        out[name] = (data, kind, fragment)

    def arch(name, arrays, fragment, **kw):
        add(name, raw_zip(members_of(arrays, **kw)), fragment)

    f4 = "'descr': '<f4', 'fortran_order': False"
    obs_data = d["obs"].tobytes()

    # The container.
    add("not_a_zip.npz", b"obs,next_obs,actions\n0.5,0.25,1\n" * 4, "is not a readable .npz (zip) archive")
    half = good_bytes["good_discrete_savez.npz"]
    add("truncated_zip_cut_in_half.npz", half[: len(half) // 2], "is not a readable .npz (zip) archive")
    # libzip reads zero bytes in memory as an empty archive, an empty file as no archive.
    add("empty_file.npz", b"", "has no member 'format_version.npy' || is not a readable .npz (zip) archive")
    add("empty_zip_archive.npz", raw_zip([]), "has no member 'format_version.npy'")
    dup = members_of(d)
    dup.insert(3, dict(dup[2]))
    add("duplicate_member_obs.npz", raw_zip(dup), "is not a readable .npz (zip) archive")

    # The .npy preamble and header of one member.
    bad_magic = bytearray(npy(d["obs"]))
    bad_magic[1:6] = b"NUMPX"
    arch("npy_bad_magic.npz", d, "'obs.npy' is not a .npy array (bad magic bytes)", raw={"obs": bytes(bad_magic)})
    arch("npy_member_too_short_for_magic.npz", d, "'obs.npy' is not a .npy array (bad magic bytes)",
         raw={"obs": b"\x93NUMPY\x01"})
    v9 = bytearray(npy(d["obs"]))
    v9[6:8] = b"\x09\x00"
    arch("npy_version_9_0.npz", d, ".npy format version 9.0 is not supported", raw={"obs": bytes(v9)})
    v11 = bytearray(npy(d["obs"]))
    v11[7] = 1
    arch("npy_version_1_1.npz", d, ".npy format version 1.1 is not supported", raw={"obs": bytes(v11)})
    arch("npy_v2_length_field_truncated.npz", d, "'obs.npy': truncated .npy header",
         raw={"obs": b"\x93NUMPY\x02\x00\x10\x00\x00"})
    long_text = "{" + f4 + ", 'shape': (5, 3), }" + " " * 10000
    arch("npy_header_len_over_10000.npz", d, "exceeds the limit of 10000",
         raw={"obs": npy_with_text(long_text, data=obs_data)})
    arch("npy_v2_header_len_over_10000.npz", d, "exceeds the limit of 10000",
         raw={"obs": npy_with_text(long_text, version=(2, 0), data=obs_data)})
    arch("npy_header_longer_than_member.npz", d, "member 'obs.npy' is truncated",
         raw={"obs": b"\x93NUMPY\x01\x00\xf6\x01" + b"{'descr': '<f4'"})
    # A header length of 0 in a member larger than the header buffer (the
    # loader once read the whole member into its 10 KB stack buffer).
    arch("npy_header_len_zero_in_large_member.npz", d, "too short",
         raw={"obs": b"\x93NUMPY\x01\x00\x00\x00" + bytes(20000)})
    arch("npy_header_len_one.npz", d, "too short", raw={"obs": b"\x93NUMPY\x01\x00\x01\x00{" + bytes(64)})

    def text(name, header_text, fragment, key="obs", data=obs_data):
        arch(name, d, fragment, raw={key: npy_with_text(header_text, data=data)})

    text("npy_header_missing_fortran_order.npz", "{'descr': '<f4', 'shape': (5, 3), }",
         "'descr', 'fortran_order' and 'shape' are required")
    text("npy_header_missing_shape.npz", "{" + f4 + ", }", "'descr', 'fortran_order' and 'shape' are required")
    text("npy_header_extra_key.npz", "{" + f4 + ", 'shape': (5, 3), 'extra': 1, }",
         "unexpected or repeated key 'extra'")
    text("npy_header_repeated_key.npz", "{" + f4 + ", 'shape': (5, 3), 'shape': (5, 3), }",
         "unexpected or repeated key 'shape'")
    text("npy_header_unterminated_string.npz", "{" + f4 + ", 'shape': (5, 3), 'sha", "unterminated string")
    text("npy_header_garbage_after_brace.npz", "{" + f4 + ", 'shape': (5, 3), } garbage",
         "text after the closing brace")
    text("npy_header_not_a_dict.npz", "['descr', '<f4']", "expected '{'")
    text("npy_header_missing_colon.npz", "{'descr' '<f4', 'fortran_order': False, 'shape': (5, 3), }",
         "expected ':'")
    text("npy_header_bad_boolean.npz", "{'descr': '<f4', 'fortran_order': 0, 'shape': (5, 3), }",
         "expected True or False")
    text("npy_header_negative_dimension.npz", "{" + f4 + ", 'shape': (-5, 3), }",
         "expected a non-negative integer")
    text("npy_header_dimension_too_large.npz", "{" + f4 + ", 'shape': (100000000000000000000, 3), }",
         "dimension too large")
    text("npy_header_too_many_dimensions.npz", "{" + f4 + ", 'shape': (" + "1, " * 33 + "), }",
         "more than 32 dimensions")
    text("npy_shape_element_count_overflows.npz", "{" + f4 + ", 'shape': (4294967296, 4294967296, 2), }",
         "the shape's element count overflows")
    text("npy_shape_byte_count_overflows.npz", "{" + f4 + ", 'shape': (4611686018427387904, 2), }",
         "the shape's byte count overflows")
    text("npy_shape_larger_than_member.npz", "{" + f4 + ", 'shape': (5, 30), }",
         "holds 60 bytes of data but its header describes 600")
    text("npy_data_longer_than_header.npz", "{" + f4 + ", 'shape': (5, 3), }",
         "holds 120 bytes of data but its header describes 60", data=obs_data * 2)

    # Dtypes pidail does not read.
    structured = np.zeros((5, 3), dtype=[("a", "<f4"), ("b", "<f4")])
    arch("dtype_structured.npz", replaced(d, obs=structured), "structured dtypes are not supported")
    arch("dtype_object.npz", replaced(d, obs=np.array([[1.0, None, 2]] * 5, dtype=object)),
         "unsupported dtype '|O'")
    arch("dtype_unicode_U5.npz", replaced(d, obs=np.full((5, 3), "hello", dtype="<U5")), "unsupported dtype '<U5'")
    arch("dtype_bytes_S3.npz", replaced(d, obs=np.full((5, 3), b"abc", dtype="|S3")), "unsupported dtype '|S3'")
    arch("dtype_complex_c8.npz", replaced(d, obs=d["obs"].astype("<c8")), "dtype '<c8' is not supported")
    arch("dtype_float16.npz", replaced(d, obs=d["obs"].astype("<f2")), "dtype '<f2' is not supported")
    arch("dtype_datetime_M8.npz", replaced(d, episode=d["episode"].astype("<M8[s]")),
         "unsupported dtype '<M8[s]'")
    arch("dtype_float_discrete_actions.npz", replaced(d, actions=d["actions"].astype(np.float32)),
         "which cannot hold integers")
    arch("dtype_float_flags.npz", replaced(d, terminated=d["terminated"].astype(np.float32)),
         "which cannot hold flags")
    arch("dtype_float_format_version.npz", replaced(d, format_version=np.float64(1)), "which cannot hold integers")

    # Missing members: one file per required key.
    for key in ["format_version", "action_count", "obs", "next_obs", "actions", "rewards", "terminated",
                "truncated", "episode", "step"]:
        arch("missing_" + key + ".npz", without(d, key), "has no member '" + key + ".npy'")

    # The scalars.
    arch("format_version_2.npz", replaced(d, format_version=np.int32(2)), "format_version is 2")
    arch("format_version_not_scalar.npz", replaced(d, format_version=np.array([1], np.int32)),
         "'format_version' must be a scalar (shape ()), not (1,)")
    arch("format_version_uint64_huge.npz", replaced(d, format_version=np.uint64(2 ** 64 - 1)),
         "outside the int64 range")
    arch("action_count_negative.npz", replaced(d, action_count=np.int32(-1)), "action_count is -1")
    arch("action_count_too_large.npz", replaced(d, action_count=np.int64(2 ** 21)), "action_count is 2097152")

    # Shapes.
    arch("discrete_actions_2d.npz", replaced(d, actions=d["actions"].reshape(5, 1)),
         "'actions' has shape (5, 1); expected (5,)")
    arch("continuous_actions_1d.npz", replaced(c, actions=c["actions"][:, 0].copy()),
         "continuous actions (action_count 0) need (5, action_dim)")
    arch("continuous_actions_zero_columns.npz", replaced(c, actions=np.zeros((5, 0), np.float32)),
         "continuous actions (action_count 0) need (5, action_dim)")
    arch("obs_1d.npz", replaced(d, obs=d["obs"][:, 0].copy()), "'obs' has shape (5,); expected (transitions, obs_dim)")
    arch("obs_3d.npz", replaced(d, obs=d["obs"].reshape(5, 3, 1)),
         "'obs' has shape (5, 3, 1); expected (transitions, obs_dim)")
    arch("obs_zero_columns.npz", replaced(d, obs=np.zeros((5, 0), np.float32), next_obs=np.zeros((5, 0), np.float32)),
         "obs_dim must lie in [1, 1048576]")
    arch("next_obs_shape_mismatch.npz", replaced(d, next_obs=d["next_obs"][:, :2].copy()),
         "'next_obs' has shape (5, 2); expected (5, 3)")
    arch("rewards_length_mismatch.npz", replaced(d, rewards=d["rewards"][:4].copy()),
         "'rewards' has shape (4,); expected (5,)")
    arch("step_length_mismatch.npz", replaced(d, step=np.arange(6)), "'step' has shape (6,); expected (5,)")
    arch("deviated_length_mismatch.npz", replaced(d, deviated=d["deviated"][:3].copy()),
         "'deviated' has shape (3,); expected (5,)")
    arch("demonstrator_length_mismatch.npz", replaced(d, demonstrator=np.zeros((5, 1), np.int32)),
         "'demonstrator' has shape (5, 1); expected (5,)")

    # Values.
    arch("obs_nan.npz", with_value(d, "obs", (1, 2), np.nan), "obs[1][2] is NaN")
    arch("next_obs_minus_inf.npz", with_value(d, "next_obs", (4, 0), -np.inf), "next_obs[4][0] is -Inf")
    arch("reward_plus_inf.npz", with_value(d, "rewards", 3, np.inf), "rewards[3] is +Inf")
    arch("continuous_action_nan.npz", with_value(c, "actions", (2, 1), np.nan), "actions[2][1] is NaN")
    arch("obs_float64_outside_float32.npz", with_value(d, "obs", (2, 1), 1e300, dtype=np.float64),
         "'obs'[7] is 1e+300, outside the float32 range")
    arch("discrete_action_equals_action_count.npz", with_value(d, "actions", 2, 3),
         "actions[2] is 3; discrete actions lie in [0, 3)")
    arch("discrete_action_minus_one.npz", with_value(d, "actions", 0, -1),
         "actions[0] is -1; discrete actions lie in [0, 3)")
    arch("discrete_action_int64_2_pow_40.npz", with_value(d, "actions", 1, 2 ** 40, dtype=np.int64),
         "'actions'[1] is 1099511627776, outside the int32 range")
    arch("flag_value_2_int8.npz", with_value(d, "terminated", 0, 2, dtype=np.int8),
         "'terminated'[0] is 2; flags must be 0 or 1")
    raw_bool = d["truncated"].astype(np.uint8)
    raw_bool[1] = 2
    arch("flag_value_2_in_bool_bytes.npz", replaced(d, truncated=raw_bool.view(np.bool_)),
         "truncated[1] is 2; flags must be 0 or 1")
    arch("deviated_value_minus_one.npz", with_value(d, "deviated", 4, -1, dtype=np.int16),
         "'deviated'[4] is -1; flags must be 0 or 1")
    arch("terminated_and_truncated.npz", with_value(d, "truncated", 2, True), "transition 2 is both terminated and truncated")
    arch("terminated_before_episode_end.npz", with_value(d, "terminated", 1, True),
         "transition 1 of episode 0 is marked terminated but the episode continues")
    arch("truncated_before_episode_end.npz", with_value(d, "truncated", 3, True),
         "transition 3 of episode 1 is marked truncated but the episode continues")
    arch("episode_ids_decreasing.npz",
         replaced(d, episode=np.array([0, 0, 0, 1, 1]) * -1 + 1, step=np.array([0, 1, 2, 0, 1])),
         "episode[3] is 0 after 1; episode ids must not decrease")
    arch("negative_episode_id.npz", with_value(d, "episode", 0, -1), "episode[0] is -1; ids must be >= 0")
    arch("steps_not_increasing.npz", with_value(d, "step", 2, 1), "step[2] is 1 after 1 in episode 0; steps must increase")
    arch("negative_step.npz", replaced(d, step=np.array([-1, 0, 1, 0, 1])), "step[0] is -1; steps must be >= 0")
    arch("negative_demonstrator.npz", with_value(d, "demonstrator", 3, -1),
         "demonstrator[3] is -1; ids must be >= 0")
    arch("demonstrator_uint32_outside_int32.npz", replaced(d, demonstrator=np.array([0, 0, 2 ** 31, 1, 1], np.uint32)),
         "'demonstrator'[2] is 2147483648, outside the int32 range")

    # Members stored in ways pidail does not read.
    enc = members_of(d)
    enc[2].update(password=b"pidail", method="store")
    add("member_encrypted_pkware.npz", raw_zip(enc), "member 'obs.npy' is encrypted")
    named = [(k + ".npy", npy(v)) for k, v in ordered(d).items()]
    add("member_bzip2.npz", _mixed_methods(named, {"obs.npy": zipfile.ZIP_BZIP2}),
        "'obs.npy' uses compression method 12; only stored and deflated members are read")
    add("member_lzma.npz", _mixed_methods(named, {"rewards.npy": zipfile.ZIP_LZMA}),
        "'rewards.npy' uses compression method 14; only stored and deflated members are read")
    arch("zip_bomb_claim_4_gib.npz", d, "beyond what deflate can produce",
         overrides={"obs": {"claim_size": 0xF0000000}})
    arch("zip_bomb_claim_zip64_2_pow_62.npz", d, "beyond what deflate can produce",
         overrides={"obs": {"claim_size": 2 ** 62, "zip64": True}})
    arch("stored_member_size_mismatch.npz", d, "'obs.npy' claims 248 bytes but occupies 188",
         method="store", overrides={"obs": {"claim_size": 248}})
    crc = bytearray(raw_zip(members_of(d, method="store")))
    at = crc.index(npy(d["rewards"])) + 128  # the first reward's lowest mantissa byte
    crc[at] ^= 1
    add("stored_member_crc_mismatch.npz", bytes(crc), "'rewards.npy' is corrupt: CRC error")

    # Within the format but over the fuzz target's 64 MiB memory limit: 8
    # transitions of 2^20 uint8 observations take 8 * (8 * 2^20 + ...) bytes
    # as float32 columns.
    big_obs = np.zeros((8, 1 << 20), np.uint8)
    over = dataset(n_eps=(8,), seed=13)
    over.update(obs=big_obs, next_obs=big_obs)
    add("memory_limit_exceeded.npz", raw_zip(members_of(over)), "more than the memory limit", kind="out_of_memory")
    return out


def _mixed_methods(named, methods):
    """Members deflated, except those `methods` names, compressed as given."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, data in named:
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = methods.get(name, zipfile.ZIP_DEFLATED)
            z.writestr(info, data)
    return buf.getvalue()


# ---- .npy reference for the npy tests ---------------------------------------------------

HEADER_DTYPES = ["<f4", "<f8", ">f4", ">f8", "|b1", "|i1", "|u1", "<i2", ">i2", "<u2", "<i4", ">i4",
                 "<u4", ">u4", "<i8", ">i8", "<u8", ">u8"]
HEADER_SHAPES = [(), (0,), (1,), (5,), (5, 3), (0, 3), (3, 0), (2, 3, 4), (1048576, 1048576),
                 (10 ** 12,), (10 ** 19, 1), (7, 10 ** 15, 3)]


def naive_text_length(descr, shape):
    dims = ", ".join(str(d) for d in shape) + ("," if len(shape) == 1 else "")
    return len("{'descr': '%s', 'fortran_order': False, 'shape': (%s), }" % (descr, dims))


def naive_header_length(descr, shape):
    """The header length of a simpler padding (the one make_npy_header had
    before it copied numpy's): no growth room, no extra 64 bytes when the
    text is already aligned."""
    t = naive_text_length(descr, shape) + 1
    return 10 + t + (64 - (10 + t) % 64) % 64


def npy_reference():
    headers = []

    def add_header(descr, shape, fortran=False, version=(1, 0)):
        b = npy_header(descr, shape, fortran, version)
        prefix = 10 if version == (1, 0) else 12
        headers.append({"descr": descr, "shape": list(shape), "fortran_order": fortran,
                        "version": list(version), "preamble_hex": b[:prefix].hex(),
                        "text": b[prefix:].decode("utf-8" if version == (3, 0) else "latin1")})

    for descr in HEADER_DTYPES:
        for shape in HEADER_SHAPES:
            add_header(descr, shape)
    # Shapes where numpy's padding rules matter (room for the first dimension
    # to grow to 21 digits; a full 64 bytes of padding when the text is
    # already aligned): a simpler padding gives other bytes for these. Every
    # 64th such shape of up to 5 dimensions, plus one that is exactly aligned.
    mismatches = []
    aligned = None
    for nd in range(1, 6):
        for digits in itertools.product((1, 4, 9, 15, 19, 20), repeat=nd):
            shape = tuple(10 ** (d - 1) for d in digits)
            numpy_len = len(npy_header("<f4", shape))
            if numpy_len != naive_header_length("<f4", shape):
                mismatches.append(shape)
                if aligned is None and naive_header_length("<f4", shape) == 10 + naive_text_length("<f4", shape) + 1:
                    aligned = shape
    assert mismatches and aligned is not None
    for shape in mismatches[::64] + [aligned]:
        add_header("<f4", shape)
    for descr in ("<f4", ">i8", "|b1"):
        for shape in ((5, 3), (4,), (), (2, 3, 4)):
            add_header(descr, shape, fortran=True)
            add_header(descr, shape, version=(2, 0))
            add_header(descr, shape, version=(3, 0))

    arrays = []

    def add_array(values, descr):
        # Float values are given as float.hex() strings (exact, and JSON has
        # no infinities); "float32" is each value as numpy casts it to float32.
        a = np.array(values).astype(descr)
        native = a.astype(a.dtype.newbyteorder("="))
        vals = [float(v).hex() if a.dtype.kind == "f" else v.item() for v in native]
        arrays.append({"descr": descr, "values": vals, "data_hex": a.tobytes().hex(),
                       "float32": [float(v).hex() for v in native.astype(np.float32)]})

    add_array([0.0, -0.0, 1.5, -2.25, 3.4028234663852886e38, 1e-45, float("inf"), -float("inf")], "<f4")
    add_array([0.0, -0.0, 1.5, -2.25, 3.4028234663852886e38, 1e-45, float("inf"), -float("inf")], ">f4")
    add_array([0.1, -1e-300, 1e-320, 123456.789, 3.4028234663852886e38, -1.0], "<f8")
    add_array([0.1, -1e-300, 1e-320, 123456.789, 3.4028234663852886e38, -1.0], ">f8")
    add_array([False, True, True, False], "|b1")
    for descr, lo, hi in (("|i1", -128, 127), ("|u1", 0, 255), ("<i2", -32768, 32767), (">i2", -32768, 32767),
                          ("<u2", 0, 65535), (">u2", 0, 65535), ("<i4", -2 ** 31, 2 ** 31 - 1),
                          (">i4", -2 ** 31, 2 ** 31 - 1), ("<u4", 0, 2 ** 32 - 1), (">u4", 0, 2 ** 32 - 1),
                          ("<i8", -2 ** 63, 2 ** 63 - 1), (">i8", -2 ** 63, 2 ** 63 - 1),
                          ("<u8", 0, 2 ** 64 - 1), (">u8", 0, 2 ** 64 - 1)):
        vals = sorted({lo, hi, 0, 1, lo // 3, hi // 5, 258 if hi > 258 else 2})
        add_array(np.array(vals, dtype=object), descr)
    return {"numpy_version": np.__version__, "headers": headers, "arrays": arrays}


# ---- main ---------------------------------------------------------------------------------


def write_json_lines(f, obj):
    """JSON with one list element per line: compact, yet diffs stay readable."""
    f.write("{\n")
    items = list(obj.items())
    for i, (key, value) in enumerate(items):
        f.write(" %s: " % json.dumps(key))
        if isinstance(value, list):
            f.write("[\n" + ",\n".join("  " + json.dumps(v) for v in value) + "\n ]")
        else:
            f.write(json.dumps(value))
        f.write(",\n" if i + 1 < len(items) else "\n")
    f.write("}\n")


def clear(directory, suffix):
    os.makedirs(directory, exist_ok=True)
    for name in os.listdir(directory):
        if name.endswith(suffix):
            os.remove(os.path.join(directory, name))


def main():
    if not hasattr(np.lib.format, "write_array_header_1_0"):
        sys.exit("numpy.lib.format lacks the header writers this script needs")
    clear(CORPUS, ".npz")
    clear(BAD, ".npz")
    os.makedirs(FIXTURES, exist_ok=True)

    expected = {}
    good_bytes = {}
    for name, (write, _) in sorted(good_files().items()):
        path = os.path.join(CORPUS, name)
        write(path)
        with open(path, "rb") as f:
            good_bytes[name] = f.read()
        with zipfile.ZipFile(path) as z:
            assert z.testzip() is None, name
        expected[name] = expected_values(path)
    with open(os.path.join(FIXTURES, "good_expected.json"), "w") as f:
        json.dump({"comment": "written by tests/fuzz/make_npz_corpus.py from np.load of each file",
                   "numpy_version": np.__version__, "files": expected}, f, indent=1, sort_keys=True)
        f.write("\n")

    rows = []
    for name, (data, kind, fragment) in sorted(bad_files(good_bytes).items()):
        with open(os.path.join(BAD, name), "wb") as f:
            f.write(data)
        assert "\t" not in fragment and "\n" not in fragment
        rows.append("%s\t%s\t%s\n" % (name, kind, fragment))
    with open(REASONS, "w") as f:
        f.write("# file\texpected pidail::ErrorKind\ta fragment of the message (tests/fuzz/make_npz_corpus.py)\n")
        f.writelines(rows)

    # The encrypted member really is encrypted: zipfile decrypts it with the password.
    with zipfile.ZipFile(os.path.join(BAD, "member_encrypted_pkware.npz")) as z:
        assert z.read("obs.npy", pwd=b"pidail") == npy(dataset()["obs"])

    with open(os.path.join(FIXTURES, "npy_reference.json"), "w") as f:
        write_json_lines(f, npy_reference())

    total = sum(os.path.getsize(os.path.join(dp, n)) for base in (CORPUS, BAD)
                for dp, _, names in os.walk(base) for n in names)
    print("wrote %d good seeds and %d bad files (%d bytes)" % (len(expected), len(rows), total))


if __name__ == "__main__":
    main()
