# Runs train_expert briefly on Pendulum-v1 and checks what it promises: one
# checkpoint file per evaluation, named by its step, and the final policy.
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
execute_process(
  COMMAND "${PROGRAM}" Pendulum-v1 "${DIR}/pendulum" --steps=3000 --learning_starts=500 --width=32
          --eval_every=1000 --eval_episodes=2 --final_episodes=5 --seed=3
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "train_expert failed (${rc}):\n${out}\n${err}")
endif()
foreach(step 1000 2000 3000)
  if(NOT EXISTS "${DIR}/pendulum-${step}.pidail")
    message(FATAL_ERROR "no checkpoint at step ${step}:\n${out}")
  endif()
  if(NOT out MATCHES "checkpoint\t${step}\t-[0-9]+[.][0-9][0-9]\t")
    message(FATAL_ERROR "no checkpoint line for step ${step}:\n${out}")
  endif()
endforeach()
if(NOT EXISTS "${DIR}/pendulum.pidail" OR NOT out MATCHES "final\t5 episodes\t-[0-9]")
  message(FATAL_ERROR "no final policy:\n${out}")
endif()
# A bad key is refused by name, before any training.
execute_process(COMMAND "${PROGRAM}" Pendulum-v1 "${DIR}/x" --stepz=5 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--stepz=5: unknown argument")
  message(FATAL_ERROR "an unknown key was not refused (${rc}): ${err}")
endif()
