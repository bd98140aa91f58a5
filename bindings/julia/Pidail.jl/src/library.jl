# Finding and opening libpidail, looking up its functions, and checking that its binary interface
# is the one these bindings were generated for. See the top of src/Pidail.jl for why calls go
# through looked-up pointers. What to look for comes from the headers, through
# src/generated/: `C_FUNCTIONS`, `ABI_VERSION`, `VERSION_STRING`, `SONAME` and `SONAME_VERSION`.

# The handle `Libdl.dlopen` returned and the path it was opened from; set by `load_library!`.
const LIBRARY_HANDLE = Ref{Ptr{Cvoid}}(C_NULL)
const LIBRARY_PATH = Ref{String}("")

# name => function pointer in the open library; filled by `load_library!`, read-only afterwards
# (so concurrent reads from several threads are safe).
const FUNCTION_POINTERS = Dict{Symbol,Ptr{Cvoid}}()

"""
    cfn(name) -> Ptr{Cvoid}

The address of the C function `name` in the loaded library: the first argument of every ccall.
"""
@inline cfn(name::Symbol) = FUNCTION_POINTERS[name]::Ptr{Cvoid}

# File names a PIDAIL_LIB_DIR folder may hold, the SONAME of this ABI first.
function library_file_names()
    if Sys.iswindows()
        return ["pidail.dll", "libpidail.dll"]
    elseif Sys.isapple()
        return [string("libpidail.", SONAME_VERSION, ".dylib"), "libpidail.dylib"]
    else
        return [SONAME, "libpidail.so"]
    end
end

# The places to try, in order, and what they came from (for the error message).
function library_candidates()
    path = get(ENV, "PIDAIL_LIBRARY", "")
    if !isempty(path)
        return [path], "PIDAIL_LIBRARY"
    end
    dir = get(ENV, "PIDAIL_LIB_DIR", "")
    if !isempty(dir)
        return [joinpath(dir, name) for name in library_file_names()], "PIDAIL_LIB_DIR"
    end
    # A bare name: Libdl searches DL_LOAD_PATH, then the system loader's path (LD_LIBRARY_PATH,
    # the ld.so cache, ...), adding the platform's extension; the SONAME covers an installation
    # without the development symlink.
    names = Sys.islinux() ? ["libpidail", SONAME] : ["libpidail"]
    return names, "the system loader's search path"
end

"""
    load_library!()

Open libpidail (`PIDAIL_LIBRARY`, else `PIDAIL_LIB_DIR`, else the loader's search), resolve every
function in `C_FUNCTIONS`, and refuse a library whose ABI differs from `ABI_VERSION`. Called by
`__init__`; throws an `ErrorException` that says what was tried and why it failed.
"""
function load_library!()
    candidates, origin = library_candidates()
    failures = String[]
    for candidate in candidates
        handle = C_NULL
        try
            handle = Libdl.dlopen(candidate)
        catch err
            push!(failures, string("  ", candidate, ": ", sprint(showerror, err)))
        end
        handle == C_NULL && continue
        resolve_functions!(handle, candidate)
        check_abi(candidate)
        return nothing
    end
    error("Pidail could not load libpidail from ", origin, ":\n", join(failures, "\n"),
          "\nSet PIDAIL_LIBRARY to the library's path (for example build/release/src/libpidail.so) ",
          "or PIDAIL_LIB_DIR to its folder, or install pidail where the system loader finds it.")
end

function resolve_functions!(handle::Ptr{Cvoid}, path::AbstractString)
    pointers = Dict{Symbol,Ptr{Cvoid}}()
    missing_names = Symbol[]
    for name in C_FUNCTIONS
        p = Libdl.dlsym_e(handle, name)
        if p == C_NULL
            push!(missing_names, name)
        else
            pointers[name] = p
        end
    end
    if !isempty(missing_names)
        error("Pidail: ", path, " lacks ", length(missing_names), " function(s) these bindings call: ",
              join(missing_names, ", "), ". Is it an older or newer pidail than ", VERSION_STRING, "?")
    end
    empty!(FUNCTION_POINTERS)
    merge!(FUNCTION_POINTERS, pointers)
    LIBRARY_HANDLE[] = handle
    LIBRARY_PATH[] = path
    return nothing
end

function check_abi(path::AbstractString)
    found = abi_version()
    if found != ABI_VERSION
        error("Pidail: ", path, " is pidail ", library_version(), " with ABI version ", Int(found),
              ", but these bindings were generated for ABI version ", Int(ABI_VERSION),
              " (pidail ", VERSION_STRING, ", ", SONAME, "); load the pidail these bindings belong to, ",
              "or regenerate the bindings from its headers.")
    end
    return nothing
end

"""
    abi_version() -> UInt32

The loaded library's `PIDAIL_ABI_VERSION`; `__init__` refuses one that differs from
`Pidail.ABI_VERSION`.
"""
abi_version() = pidail_abi_version()

"""
    library_version_number() -> UInt32

The loaded library's `MAJOR * 10000 + MINOR * 100 + PATCH` (`PIDAIL_VERSION_NUMBER`, 200 for 0.2.0).
"""
library_version_number() = pidail_version_number()

"""
    library_version() -> VersionNumber

The loaded library's version, e.g. `v"0.2.0"`.
"""
library_version() = VersionNumber(unsafe_string(pidail_version_string()))

"""
    library_path() -> String

The file libpidail was opened from (as given: an environment variable's value or a bare name the
loader resolved).
"""
library_path() = LIBRARY_PATH[]
