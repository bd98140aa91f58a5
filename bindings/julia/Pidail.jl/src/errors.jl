# The errors every wrapper throws. The library never raises: each fallible call returns a status
# and leaves a thread-local message naming the argument and value at fault; `check` turns a failed
# status into a PidailError carrying both, read before anything else can run a pidail call on this
# thread and replace the message. The status codes themselves, `Status` (`OK`, `EINVAL`, ...), are
# generated from errors.h into src/generated/types.jl.

"""
    PidailError <: Exception

A failed pidail call. Fields: `status::Status` (`ERROR` for a code this version does not know),
`code::Int32` (the raw status), `func::Symbol` (the C function that failed) and `message::String`
(the library's message, which names the argument and the value that were wrong).
"""
struct PidailError <: Exception
    status::Status
    code::Int32
    func::Symbol
    message::String
end

function Base.showerror(io::IO, e::PidailError)
    print(io, "PidailError: ", e.status, " (", e.code, ", ", status_string(e.code), "): ", e.message)
    # The message starts with the C function's name; say it when it somehow does not.
    startswith(e.message, string(e.func)) || print(io, " [in ", e.func, "]")
    return nothing
end

"""
    ClosedHandleError <: Exception

Using a handle (a `Dataset`, `Clustering`, `PruneReport`, `Env`, `VecEnv` or `Policy`) after
`close` was called on it.
"""
struct ClosedHandleError <: Exception
    kind::Symbol
end

Base.showerror(io::IO, e::ClosedHandleError) =
    print(io, "ClosedHandleError: this ", e.kind, " was closed; its pidail handle is released")

"""The `Status` of a raw code; `ERROR` for a code this version of the bindings does not know."""
function status_of(code::Integer)
    for s in instances(Status)
        Int32(s) == code && return s
    end
    return ERROR
end

"""
    status_string(code) -> String

The library's short description of a status code, e.g. `"invalid argument"` for `Pidail.EINVAL`.
"""
status_string(code::Integer) = unsafe_string(pidail_status_string(Int32(code)))
status_string(s::Status) = status_string(Int32(s))

"""
    last_error_message() -> String

The message of the last failed pidail call on this thread (`""` when none failed since the thread
started or since [`clear_error`](@ref)). Wrappers already put it into each `PidailError`.
"""
last_error_message() = unsafe_string(pidail_last_error_message())

"""
    clear_error()

Forget this thread's last error message.
"""
function clear_error()
    pidail_clear_error()
    return nothing
end

"""
    check(code, func)

Throw a `PidailError` for a failed status, with the message of the failure; do nothing for `OK`.
Called right after each ccall, before any other pidail call can replace the thread's message.
"""
@inline function check(code::Int32, func::Symbol)
    code == Int32(OK) && return nothing
    throw_status(code, func)
end

@noinline function throw_status(code::Int32, func::Symbol)
    message = last_error_message()
    throw(PidailError(status_of(code), code, func, message))
end
