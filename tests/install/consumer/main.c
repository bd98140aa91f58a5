/* Links against an installed libpidail and checks that the header it was
   compiled with and the library it loaded agree. */
#include <pidail/pidail.h>
#include <stdio.h>

int main(void) {
    pidail_dataset* ds = NULL;
    if (pidail_abi_version() != PIDAIL_ABI_VERSION || pidail_version_number() != PIDAIL_VERSION_NUMBER) {
        fprintf(stderr, "header %s, library %s\n", PIDAIL_VERSION_STRING, pidail_version_string());
        return 1;
    }
    if (pidail_dataset_create(&ds, 4, PIDAIL_ACTION_DISCRETE, 2) != PIDAIL_OK) {
        fprintf(stderr, "%s\n", pidail_last_error_message());
        return 1;
    }
    pidail_dataset_free(ds);
    printf("installed pidail %s works\n", pidail_version_string());
    return 0;
}
