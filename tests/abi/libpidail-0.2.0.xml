<abi-corpus version='2.1' architecture='elf-amd-x86_64' soname='libpidail.so.0.2'>
  <elf-needed>
    <dependency name='libopenblas.so.0'/>
    <dependency name='libbox2d.so.2'/>
    <dependency name='libcairo.so.2'/>
    <dependency name='liblapacke.so.3'/>
    <dependency name='libzip.so.4'/>
    <dependency name='libz.so.1'/>
    <dependency name='libhdf5_serial.so.103'/>
    <dependency name='libstdc++.so.6'/>
    <dependency name='libm.so.6'/>
    <dependency name='libgcc_s.so.1'/>
    <dependency name='libc.so.6'/>
    <dependency name='ld-linux-x86-64.so.2'/>
  </elf-needed>
  <elf-function-symbols>
    <elf-symbol name='pidail_abi_version' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_agglomerative_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_agglomerative_fit' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_bc_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_bc_train' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clear_error' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_centers' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_count' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_cut' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_dendrogram' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_dim' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_free' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_inertia' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_labels' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_predict' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_clustering_size' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_collect' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_add_episode' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_append' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_create' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_free' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_load' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_load_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_observations' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_save' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_select' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dataset_view_get' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dqfd_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dqfd_train' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_dqfd_train_vec' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_action_space' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_create_custom' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_free' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_get_state' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_make' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_observation_space' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_render' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_reset' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_set_state' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_step' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_env_step_discrete' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_evaluate' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_experiment_check' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_experiment_run' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_expert_make' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_kmeans_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_kmeans_fit' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_last_error_message' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_noise_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_act' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_act_batch' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_act_discrete' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_action_space' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_create_custom' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_free' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_load' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_observation_dim' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_policy_save' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_free' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_group' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_group_count' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_keep' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_kept' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_quality' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_size' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_report_threshold' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_with_agglomerative' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_prune_with_kmeans' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_sqil_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_sqil_train' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_sqil_train_vec' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_status_string' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_tabular_def_init' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_tabular_train' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_action_space' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_free' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_make' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_observation_space' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_reset' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_size' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_vec_env_step' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_version_number' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
    <elf-symbol name='pidail_version_string' type='func-type' binding='global-binding' visibility='default-visibility' is-defined='yes'/>
  </elf-function-symbols>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/base_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <type-decl name='char' size-in-bits='8' id='type-id-1'/>
    <type-decl name='int' size-in-bits='32' id='type-id-2'/>
    <typedef-decl name='__int32_t' type-id='type-id-2' filepath='/usr/include/x86_64-linux-gnu/bits/types.h' line='41' column='1' id='type-id-3'/>
    <typedef-decl name='__uint32_t' type-id='type-id-4' filepath='/usr/include/x86_64-linux-gnu/bits/types.h' line='42' column='1' id='type-id-5'/>
    <typedef-decl name='int32_t' type-id='type-id-3' filepath='/usr/include/x86_64-linux-gnu/bits/stdint-intn.h' line='26' column='1' id='type-id-6'/>
    <typedef-decl name='pidail_status' type-id='type-id-6' filepath='/work/wt-abi/include/pidail/base.h' line='60' column='1' id='type-id-7'/>
    <typedef-decl name='uint32_t' type-id='type-id-5' filepath='/usr/include/x86_64-linux-gnu/bits/stdint-uintn.h' line='26' column='1' id='type-id-8'/>
    <type-decl name='unsigned int' size-in-bits='32' id='type-id-4'/>
    <qualified-type-def type-id='type-id-1' const='yes' id='type-id-9'/>
    <pointer-type-def type-id='type-id-9' size-in-bits='64' id='type-id-10'/>
    <type-decl name='void' id='type-id-11'/>
    <function-decl name='pidail_last_error_message' mangled-name='pidail_last_error_message' filepath='/work/wt-abi/src/capi/base_api.cpp' line='23' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_last_error_message'>
      <return type-id='type-id-10'/>
    </function-decl>
    <function-decl name='pidail_clear_error' mangled-name='pidail_clear_error' filepath='/work/wt-abi/src/capi/base_api.cpp' line='27' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clear_error'>
      <return type-id='type-id-11'/>
    </function-decl>
    <function-decl name='pidail_status_string' mangled-name='pidail_status_string' filepath='/work/wt-abi/src/capi/base_api.cpp' line='31' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_status_string'>
      <parameter type-id='type-id-7' name='status' filepath='/work/wt-abi/src/capi/base_api.cpp' line='31' column='1'/>
      <return type-id='type-id-10'/>
    </function-decl>
    <function-decl name='pidail_version_number' mangled-name='pidail_version_number' filepath='/work/wt-abi/src/capi/base_api.cpp' line='51' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_version_number'>
      <return type-id='type-id-8'/>
    </function-decl>
    <function-decl name='pidail_version_string' mangled-name='pidail_version_string' filepath='/work/wt-abi/src/capi/base_api.cpp' line='55' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_version_string'>
      <return type-id='type-id-10'/>
    </function-decl>
    <function-decl name='pidail_abi_version' mangled-name='pidail_abi_version' filepath='/work/wt-abi/src/capi/base_api.cpp' line='59' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_abi_version'>
      <return type-id='type-id-8'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/cluster_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <type-decl name='bool' size-in-bits='8' id='type-id-12'/>
    <type-decl name='double' size-in-bits='64' id='type-id-13'/>
    <enum-decl name='pidail_kmeans_algorithm' filepath='/work/wt-abi/include/pidail/cluster.h' line='38' column='1' id='type-id-14'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_KMEANS_AUTO' value='0'/>
      <enumerator name='PIDAIL_KMEANS_LLOYD' value='1'/>
      <enumerator name='PIDAIL_KMEANS_HAMERLY' value='2'/>
    </enum-decl>
    <enum-decl name='pidail_linkage' filepath='/work/wt-abi/include/pidail/cluster.h' line='30' column='1' id='type-id-16'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_LINKAGE_SINGLE' value='0'/>
      <enumerator name='PIDAIL_LINKAGE_COMPLETE' value='1'/>
      <enumerator name='PIDAIL_LINKAGE_AVERAGE' value='2'/>
      <enumerator name='PIDAIL_LINKAGE_WARD' value='3'/>
    </enum-decl>
    <enum-decl name='pidail_metric' filepath='/work/wt-abi/include/pidail/cluster.h' line='23' column='1' id='type-id-17'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_METRIC_L2' value='0'/>
      <enumerator name='PIDAIL_METRIC_L1' value='1'/>
      <enumerator name='PIDAIL_METRIC_COSINE' value='2'/>
    </enum-decl>
    <type-decl name='float' size-in-bits='32' id='type-id-18'/>
    <type-decl name='long int' size-in-bits='64' id='type-id-19'/>
    <class-decl name='pidail_agglomerative_def' size-in-bits='512' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='66' column='1' id='type-id-20'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='67' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='metric' type-id='type-id-21' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='68' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='linkage' type-id='type-id-22' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='69' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='distance_threshold' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='70' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='n_clusters' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='73' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='standardize' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='75' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='threads' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='76' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='progress' type-id='type-id-23' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='77' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='78' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='memory_limit' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='79' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_kmeans_def' size-in-bits='576' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='45' column='1' id='type-id-26'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='46' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='k' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='47' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='n_init' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='48' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='max_iter' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='49' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='tol' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='50' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='53' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='standardize' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='54' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='288'>
        <var-decl name='threads' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='56' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='progress' type-id='type-id-23' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='57' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='58' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='algorithm' type-id='type-id-27' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='59' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='init' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/cluster.h' line='60' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_matrix_view' size-in-bits='320' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='94' column='1' id='type-id-29'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='data' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='95' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='rows' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='96' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='cols' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='97' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='row_stride' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='98' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='col_stride' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='99' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_progress' size-in-bits='448' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='67' column='1' id='type-id-31'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='68' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='stage' type-id='type-id-10' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='69' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='done' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='70' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='total' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='71' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='n_metrics' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='72' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='metric_names' type-id='type-id-32' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='73' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='metric_values' type-id='type-id-33' visibility='default' filepath='/work/wt-abi/include/pidail/base.h' line='74' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='__int64_t' type-id='type-id-19' filepath='/usr/include/x86_64-linux-gnu/bits/types.h' line='44' column='1' id='type-id-34'/>
    <typedef-decl name='__uint64_t' type-id='type-id-35' filepath='/usr/include/x86_64-linux-gnu/bits/types.h' line='45' column='1' id='type-id-36'/>
    <typedef-decl name='int64_t' type-id='type-id-34' filepath='/usr/include/x86_64-linux-gnu/bits/stdint-intn.h' line='27' column='1' id='type-id-30'/>
    <typedef-decl name='pidail_agglomerative_def' type-id='type-id-20' filepath='/work/wt-abi/include/pidail/cluster.h' line='81' column='1' id='type-id-37'/>
    <typedef-decl name='pidail_clustering' type-id='type-id-38' filepath='/work/wt-abi/include/pidail/cluster.h' line='84' column='1' id='type-id-39'/>
    <typedef-decl name='pidail_kmeans_algorithm' type-id='type-id-14' filepath='/work/wt-abi/include/pidail/cluster.h' line='42' column='1' id='type-id-27'/>
    <typedef-decl name='pidail_kmeans_def' type-id='type-id-26' filepath='/work/wt-abi/include/pidail/cluster.h' line='63' column='1' id='type-id-40'/>
    <typedef-decl name='pidail_linkage' type-id='type-id-16' filepath='/work/wt-abi/include/pidail/cluster.h' line='35' column='1' id='type-id-22'/>
    <typedef-decl name='pidail_matrix_view' type-id='type-id-29' filepath='/work/wt-abi/include/pidail/base.h' line='100' column='1' id='type-id-41'/>
    <typedef-decl name='pidail_metric' type-id='type-id-17' filepath='/work/wt-abi/include/pidail/cluster.h' line='27' column='1' id='type-id-21'/>
    <typedef-decl name='pidail_progress' type-id='type-id-31' filepath='/work/wt-abi/include/pidail/base.h' line='75' column='1' id='type-id-42'/>
    <typedef-decl name='pidail_progress_fn' type-id='type-id-43' filepath='/work/wt-abi/include/pidail/base.h' line='85' column='1' id='type-id-23'/>
    <typedef-decl name='size_t' type-id='type-id-35' filepath='/usr/lib/gcc/x86_64-linux-gnu/12/include/stddef.h' line='214' column='1' id='type-id-44'/>
    <typedef-decl name='uint64_t' type-id='type-id-36' filepath='/usr/include/x86_64-linux-gnu/bits/stdint-uintn.h' line='27' column='1' id='type-id-25'/>
    <type-decl name='unnamed-enum-underlying-type-32' is-anonymous='yes' size-in-bits='32' alignment-in-bits='32' id='type-id-15'/>
    <type-decl name='unsigned long int' size-in-bits='64' id='type-id-35'/>
    <qualified-type-def type-id='type-id-10' const='yes' id='type-id-45'/>
    <pointer-type-def type-id='type-id-45' size-in-bits='64' id='type-id-32'/>
    <qualified-type-def type-id='type-id-13' const='yes' id='type-id-46'/>
    <pointer-type-def type-id='type-id-46' size-in-bits='64' id='type-id-33'/>
    <qualified-type-def type-id='type-id-18' const='yes' id='type-id-47'/>
    <pointer-type-def type-id='type-id-47' size-in-bits='64' id='type-id-28'/>
    <qualified-type-def type-id='type-id-6' const='yes' id='type-id-48'/>
    <pointer-type-def type-id='type-id-48' size-in-bits='64' id='type-id-49'/>
    <qualified-type-def type-id='type-id-37' const='yes' id='type-id-50'/>
    <pointer-type-def type-id='type-id-50' size-in-bits='64' id='type-id-51'/>
    <qualified-type-def type-id='type-id-39' const='yes' id='type-id-52'/>
    <pointer-type-def type-id='type-id-52' size-in-bits='64' id='type-id-53'/>
    <qualified-type-def type-id='type-id-40' const='yes' id='type-id-54'/>
    <pointer-type-def type-id='type-id-54' size-in-bits='64' id='type-id-55'/>
    <qualified-type-def type-id='type-id-41' const='yes' id='type-id-56'/>
    <pointer-type-def type-id='type-id-56' size-in-bits='64' id='type-id-57'/>
    <qualified-type-def type-id='type-id-42' const='yes' id='type-id-58'/>
    <pointer-type-def type-id='type-id-58' size-in-bits='64' id='type-id-59'/>
    <pointer-type-def type-id='type-id-13' size-in-bits='64' id='type-id-60'/>
    <pointer-type-def type-id='type-id-18' size-in-bits='64' id='type-id-61'/>
    <pointer-type-def type-id='type-id-6' size-in-bits='64' id='type-id-62'/>
    <pointer-type-def type-id='type-id-37' size-in-bits='64' id='type-id-63'/>
    <pointer-type-def type-id='type-id-39' size-in-bits='64' id='type-id-64'/>
    <pointer-type-def type-id='type-id-64' size-in-bits='64' id='type-id-65'/>
    <pointer-type-def type-id='type-id-40' size-in-bits='64' id='type-id-66'/>
    <pointer-type-def type-id='type-id-67' size-in-bits='64' id='type-id-43'/>
    <pointer-type-def type-id='type-id-11' size-in-bits='64' id='type-id-24'/>
    <function-decl name='pidail_kmeans_def_init' mangled-name='pidail_kmeans_def_init' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='41' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_kmeans_def_init'>
      <parameter type-id='type-id-66' name='def' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='41' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='41' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_agglomerative_def_init' mangled-name='pidail_agglomerative_def_init' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='42' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_agglomerative_def_init'>
      <parameter type-id='type-id-63' name='def' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='42' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='42' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_kmeans_fit' mangled-name='pidail_kmeans_fit' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='46' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_kmeans_fit'>
      <parameter type-id='type-id-57' name='x' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='46' column='1'/>
      <parameter type-id='type-id-55' name='def' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='46' column='1'/>
      <parameter type-id='type-id-65' name='out' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='47' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_agglomerative_fit' mangled-name='pidail_agglomerative_fit' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='59' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_agglomerative_fit'>
      <parameter type-id='type-id-57' name='x' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='59' column='1'/>
      <parameter type-id='type-id-51' name='def' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='59' column='1'/>
      <parameter type-id='type-id-65' name='out' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='60' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_clustering_size' mangled-name='pidail_clustering_size' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='74' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_size'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='74' column='1'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='pidail_clustering_dim' mangled-name='pidail_clustering_dim' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='78' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_dim'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='78' column='1'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='pidail_clustering_count' mangled-name='pidail_clustering_count' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='82' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_count'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='82' column='1'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='pidail_clustering_labels' mangled-name='pidail_clustering_labels' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='86' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_labels'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='86' column='1'/>
      <return type-id='type-id-49'/>
    </function-decl>
    <function-decl name='pidail_clustering_inertia' mangled-name='pidail_clustering_inertia' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='90' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_inertia'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='90' column='1'/>
      <return type-id='type-id-13'/>
    </function-decl>
    <function-decl name='pidail_clustering_centers' mangled-name='pidail_clustering_centers' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='94' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_centers'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='94' column='1'/>
      <parameter type-id='type-id-61' name='out' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='94' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='94' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_clustering_dendrogram' mangled-name='pidail_clustering_dendrogram' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='104' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_dendrogram'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='104' column='1'/>
      <parameter type-id='type-id-60' name='z_out' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='104' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='104' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_clustering_cut' mangled-name='pidail_clustering_cut' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='121' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_cut'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='121' column='1'/>
      <parameter type-id='type-id-13' name='distance_threshold' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='121' column='1'/>
      <parameter type-id='type-id-6' name='n_clusters' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='122' column='1'/>
      <parameter type-id='type-id-65' name='out' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='122' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_clustering_predict' mangled-name='pidail_clustering_predict' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='133' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_predict'>
      <parameter type-id='type-id-53' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='133' column='1'/>
      <parameter type-id='type-id-57' name='x' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='133' column='1'/>
      <parameter type-id='type-id-62' name='labels_out' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='134' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='134' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_clustering_free' mangled-name='pidail_clustering_free' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='146' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_clustering_free'>
      <parameter type-id='type-id-64' name='c' filepath='/work/wt-abi/src/capi/cluster_api.cpp' line='146' column='1'/>
      <return type-id='type-id-11'/>
    </function-decl>
    <class-decl name='pidail_clustering' is-struct='yes' visibility='default' filepath='/work/wt-abi/src/capi/handles.hpp' line='17' column='1' is-declaration-only='yes' id='type-id-38'/>
    <function-type size-in-bits='64' id='type-id-67'>
      <parameter type-id='type-id-59'/>
      <parameter type-id='type-id-24'/>
      <return type-id='type-id-6'/>
    </function-type>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/dataset_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <enum-decl name='pidail_action_kind' filepath='/work/wt-abi/include/pidail/dataset.h' line='32' column='1' id='type-id-68'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_ACTION_DISCRETE' value='0'/>
      <enumerator name='PIDAIL_ACTION_CONTINUOUS' value='1'/>
    </enum-decl>
    <enum-decl name='pidail_file_format' filepath='/work/wt-abi/include/pidail/dataset.h' line='137' column='1' id='type-id-69'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_FORMAT_AUTO' value='0'/>
      <enumerator name='PIDAIL_FORMAT_NPZ' value='1'/>
      <enumerator name='PIDAIL_FORMAT_MINARI' value='2'/>
      <enumerator name='PIDAIL_FORMAT_D4RL' value='3'/>
    </enum-decl>
    <class-decl name='pidail_dataset_load_def' size-in-bits='192' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='145' column='1' id='type-id-70'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='146' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='format' type-id='type-id-71' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='147' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='memory_limit' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='148' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='max_episode_steps' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='150' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_dataset_view' size-in-bits='1024' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='81' column='1' id='type-id-72'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='82' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='size' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='83' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='obs_dim' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='84' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='160'>
        <var-decl name='action_dim' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='85' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='action_count' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='86' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='224'>
        <var-decl name='kind' type-id='type-id-73' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='87' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='obs' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='88' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='next_obs' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='89' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='discrete_actions' type-id='type-id-49' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='90' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='continuous_actions' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='91' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='rewards' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='92' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='terminated' type-id='type-id-74' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='93' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='truncated' type-id='type-id-74' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='94' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='episode' type-id='type-id-75' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='95' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='768'>
        <var-decl name='step' type-id='type-id-75' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='96' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='demonstrator' type-id='type-id-49' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='97' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='896'>
        <var-decl name='deviated' type-id='type-id-74' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='98' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='960'>
        <var-decl name='episode_count' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/dataset.h' line='99' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='pidail_action_kind' type-id='type-id-68' filepath='/work/wt-abi/include/pidail/dataset.h' line='35' column='1' id='type-id-73'/>
    <typedef-decl name='pidail_dataset_load_def' type-id='type-id-70' filepath='/work/wt-abi/include/pidail/dataset.h' line='152' column='1' id='type-id-76'/>
    <typedef-decl name='pidail_dataset_view' type-id='type-id-72' filepath='/work/wt-abi/include/pidail/dataset.h' line='100' column='1' id='type-id-77'/>
    <typedef-decl name='pidail_file_format' type-id='type-id-69' filepath='/work/wt-abi/include/pidail/dataset.h' line='142' column='1' id='type-id-71'/>
    <qualified-type-def type-id='type-id-30' const='yes' id='type-id-78'/>
    <pointer-type-def type-id='type-id-78' size-in-bits='64' id='type-id-75'/>
    <qualified-type-def type-id='type-id-76' const='yes' id='type-id-79'/>
    <pointer-type-def type-id='type-id-79' size-in-bits='64' id='type-id-80'/>
    <pointer-type-def type-id='type-id-76' size-in-bits='64' id='type-id-81'/>
    <pointer-type-def type-id='type-id-77' size-in-bits='64' id='type-id-82'/>
    <pointer-type-def type-id='type-id-41' size-in-bits='64' id='type-id-83'/>
    <function-decl name='pidail_dataset_load_def_init' mangled-name='pidail_dataset_load_def_init' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='61' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_load_def_init'>
      <parameter type-id='type-id-81' name='def' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='61' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='61' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_create' mangled-name='pidail_dataset_create' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='65' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_create'>
      <parameter type-id='type-id-84' name='out' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='65' column='1'/>
      <parameter type-id='type-id-6' name='obs_dim' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='65' column='1'/>
      <parameter type-id='type-id-73' name='kind' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='65' column='1'/>
      <parameter type-id='type-id-6' name='action_dim_or_count' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='66' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_add_episode' mangled-name='pidail_dataset_add_episode' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='94' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_add_episode'>
      <parameter type-id='type-id-85' name='ds' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='94' column='1'/>
      <parameter type-id='type-id-30' name='steps' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='94' column='1'/>
      <parameter type-id='type-id-28' name='obs' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='94' column='1'/>
      <parameter type-id='type-id-24' name='actions' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='95' column='1'/>
      <parameter type-id='type-id-28' name='rewards' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='95' column='1'/>
      <parameter type-id='type-id-12' name='terminated' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='95' column='1'/>
      <parameter type-id='type-id-6' name='demonstrator_id' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='96' column='1'/>
      <parameter type-id='type-id-74' name='deviated' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='96' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_view_get' mangled-name='pidail_dataset_view_get' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='115' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_view_get'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='115' column='1'/>
      <parameter type-id='type-id-82' name='out' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='115' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_select' mangled-name='pidail_dataset_select' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='145' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_select'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='145' column='1'/>
      <parameter type-id='type-id-74' name='keep' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='145' column='1'/>
      <parameter type-id='type-id-44' name='n' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='145' column='1'/>
      <parameter type-id='type-id-84' name='out' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='146' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_append' mangled-name='pidail_dataset_append' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='154' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_append'>
      <parameter type-id='type-id-85' name='dst' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='154' column='1'/>
      <parameter type-id='type-id-86' name='src' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='154' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_save' mangled-name='pidail_dataset_save' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='163' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_save'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='163' column='1'/>
      <parameter type-id='type-id-10' name='path' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='163' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_load' mangled-name='pidail_dataset_load' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='170' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_load'>
      <parameter type-id='type-id-10' name='path' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='170' column='1'/>
      <parameter type-id='type-id-80' name='def' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='170' column='1'/>
      <parameter type-id='type-id-84' name='out' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='171' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_observations' mangled-name='pidail_dataset_observations' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='180' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_observations'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='180' column='1'/>
      <parameter type-id='type-id-83' name='out' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='180' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dataset_free' mangled-name='pidail_dataset_free' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='188' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dataset_free'>
      <parameter type-id='type-id-85' name='ds' filepath='/work/wt-abi/src/capi/dataset_api.cpp' line='188' column='1'/>
      <return type-id='type-id-11'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/demo_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <enum-decl name='pidail_noise_kind' filepath='/work/wt-abi/include/pidail/demo.h' line='34' column='1' id='type-id-87'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_NOISE_NONE' value='0'/>
      <enumerator name='PIDAIL_NOISE_EPSILON' value='1'/>
      <enumerator name='PIDAIL_NOISE_GAUSSIAN' value='2'/>
      <enumerator name='PIDAIL_NOISE_INDECISIVE' value='3'/>
    </enum-decl>
    <class-decl name='pidail_noise_def' size-in-bits='512' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='43' column='1' id='type-id-88'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='44' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='kind' type-id='type-id-89' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='45' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='epsilon' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='46' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='sigma' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='47' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='region_fraction' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='48' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='regions' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='51' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='53' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='deviation_norm' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='54' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='region_episodes' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/demo.h' line='56' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='pidail_env' type-id='type-id-90' filepath='/work/wt-abi/include/pidail/env.h' line='31' column='1' id='type-id-91'/>
    <typedef-decl name='pidail_noise_def' type-id='type-id-88' filepath='/work/wt-abi/include/pidail/demo.h' line='58' column='1' id='type-id-92'/>
    <typedef-decl name='pidail_noise_kind' type-id='type-id-87' filepath='/work/wt-abi/include/pidail/demo.h' line='40' column='1' id='type-id-89'/>
    <typedef-decl name='pidail_policy' type-id='type-id-93' filepath='/work/wt-abi/include/pidail/policy.h' line='21' column='1' id='type-id-94'/>
    <qualified-type-def type-id='type-id-92' const='yes' id='type-id-95'/>
    <pointer-type-def type-id='type-id-95' size-in-bits='64' id='type-id-96'/>
    <qualified-type-def type-id='type-id-94' const='yes' id='type-id-97'/>
    <pointer-type-def type-id='type-id-97' size-in-bits='64' id='type-id-98'/>
    <pointer-type-def type-id='type-id-91' size-in-bits='64' id='type-id-99'/>
    <pointer-type-def type-id='type-id-92' size-in-bits='64' id='type-id-100'/>
    <pointer-type-def type-id='type-id-94' size-in-bits='64' id='type-id-101'/>
    <pointer-type-def type-id='type-id-101' size-in-bits='64' id='type-id-102'/>
    <function-decl name='pidail_noise_def_init' mangled-name='pidail_noise_def_init' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='62' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_noise_def_init'>
      <parameter type-id='type-id-100' name='def' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='62' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='62' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_expert_make' mangled-name='pidail_expert_make' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='66' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_expert_make'>
      <parameter type-id='type-id-10' name='env_id' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='66' column='1'/>
      <parameter type-id='type-id-10' name='options' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='66' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='66' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_collect' mangled-name='pidail_collect' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='74' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_collect'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='74' column='1'/>
      <parameter type-id='type-id-98' name='demonstrator' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='74' column='1'/>
      <parameter type-id='type-id-96' name='noise' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='75' column='1'/>
      <parameter type-id='type-id-6' name='episodes' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='75' column='1'/>
      <parameter type-id='type-id-25' name='seed' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='75' column='1'/>
      <parameter type-id='type-id-6' name='demonstrator_id' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='76' column='1'/>
      <parameter type-id='type-id-84' name='out' filepath='/work/wt-abi/src/capi/demo_api.cpp' line='76' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <class-decl name='pidail_env' is-struct='yes' visibility='default' filepath='/work/wt-abi/src/capi/handles.hpp' line='34' column='1' is-declaration-only='yes' id='type-id-90'/>
    <class-decl name='pidail_policy' is-struct='yes' visibility='default' filepath='/work/wt-abi/src/capi/handles.hpp' line='47' column='1' is-declaration-only='yes' id='type-id-93'/>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/env_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <enum-decl name='pidail_space_kind' filepath='/work/wt-abi/include/pidail/env.h' line='34' column='1' id='type-id-103'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_SPACE_DISCRETE' value='0'/>
      <enumerator name='PIDAIL_SPACE_BOX' value='1'/>
    </enum-decl>
    <class-decl name='pidail_env_callbacks' size-in-bits='896' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='176' column='1' id='type-id-104'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='177' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='observation_space' type-id='type-id-105' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='178' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='action_space' type-id='type-id-105' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='179' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='max_episode_steps' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='180' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='reset' type-id='type-id-106' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='182' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='step' type-id='type-id-107' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='184' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='768'>
        <var-decl name='destroy' type-id='type-id-108' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='185' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='186' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_space' size-in-bits='256' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='40' column='1' id='type-id-109'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='41' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='kind' type-id='type-id-110' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='42' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='n' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='43' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='dim' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='44' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='low' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='45' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='high' type-id='type-id-28' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='46' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_step_result' size-in-bits='192' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='50' column='1' id='type-id-111'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='51' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='reward' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='52' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='terminated' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='53' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='136'>
        <var-decl name='truncated' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/env.h' line='54' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='pidail_env_callbacks' type-id='type-id-104' filepath='/work/wt-abi/include/pidail/env.h' line='187' column='1' id='type-id-112'/>
    <typedef-decl name='pidail_space' type-id='type-id-109' filepath='/work/wt-abi/include/pidail/env.h' line='47' column='1' id='type-id-105'/>
    <typedef-decl name='pidail_space_kind' type-id='type-id-103' filepath='/work/wt-abi/include/pidail/env.h' line='37' column='1' id='type-id-110'/>
    <typedef-decl name='pidail_step_result' type-id='type-id-111' filepath='/work/wt-abi/include/pidail/env.h' line='55' column='1' id='type-id-113'/>
    <typedef-decl name='pidail_vec_env' type-id='type-id-114' filepath='/work/wt-abi/include/pidail/env.h' line='201' column='1' id='type-id-115'/>
    <qualified-type-def type-id='type-id-91' const='yes' id='type-id-116'/>
    <pointer-type-def type-id='type-id-116' size-in-bits='64' id='type-id-117'/>
    <qualified-type-def type-id='type-id-112' const='yes' id='type-id-118'/>
    <pointer-type-def type-id='type-id-118' size-in-bits='64' id='type-id-119'/>
    <qualified-type-def type-id='type-id-115' const='yes' id='type-id-120'/>
    <pointer-type-def type-id='type-id-120' size-in-bits='64' id='type-id-121'/>
    <pointer-type-def type-id='type-id-99' size-in-bits='64' id='type-id-122'/>
    <pointer-type-def type-id='type-id-105' size-in-bits='64' id='type-id-123'/>
    <pointer-type-def type-id='type-id-113' size-in-bits='64' id='type-id-124'/>
    <pointer-type-def type-id='type-id-115' size-in-bits='64' id='type-id-125'/>
    <pointer-type-def type-id='type-id-125' size-in-bits='64' id='type-id-126'/>
    <pointer-type-def type-id='type-id-44' size-in-bits='64' id='type-id-127'/>
    <pointer-type-def type-id='type-id-128' size-in-bits='64' id='type-id-107'/>
    <pointer-type-def type-id='type-id-129' size-in-bits='64' id='type-id-106'/>
    <pointer-type-def type-id='type-id-130' size-in-bits='64' id='type-id-131'/>
    <pointer-type-def type-id='type-id-132' size-in-bits='64' id='type-id-108'/>
    <function-decl name='pidail_env_make' mangled-name='pidail_env_make' filepath='/work/wt-abi/src/capi/env_api.cpp' line='46' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_make'>
      <parameter type-id='type-id-10' name='id' filepath='/work/wt-abi/src/capi/env_api.cpp' line='46' column='1'/>
      <parameter type-id='type-id-10' name='options' filepath='/work/wt-abi/src/capi/env_api.cpp' line='46' column='1'/>
      <parameter type-id='type-id-122' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='46' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_observation_space' mangled-name='pidail_env_observation_space' filepath='/work/wt-abi/src/capi/env_api.cpp' line='54' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_observation_space'>
      <parameter type-id='type-id-117' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='54' column='1'/>
      <parameter type-id='type-id-123' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='54' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_action_space' mangled-name='pidail_env_action_space' filepath='/work/wt-abi/src/capi/env_api.cpp' line='61' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_action_space'>
      <parameter type-id='type-id-117' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='61' column='1'/>
      <parameter type-id='type-id-123' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='61' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_reset' mangled-name='pidail_env_reset' filepath='/work/wt-abi/src/capi/env_api.cpp' line='68' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_reset'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='68' column='1'/>
      <parameter type-id='type-id-25' name='seed' filepath='/work/wt-abi/src/capi/env_api.cpp' line='68' column='1'/>
      <parameter type-id='type-id-61' name='obs_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='68' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='68' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_step' mangled-name='pidail_env_step' filepath='/work/wt-abi/src/capi/env_api.cpp' line='78' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_step'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='78' column='1'/>
      <parameter type-id='type-id-28' name='action' filepath='/work/wt-abi/src/capi/env_api.cpp' line='78' column='1'/>
      <parameter type-id='type-id-44' name='action_len' filepath='/work/wt-abi/src/capi/env_api.cpp' line='78' column='1'/>
      <parameter type-id='type-id-61' name='obs_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='78' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='79' column='1'/>
      <parameter type-id='type-id-124' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='79' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_step_discrete' mangled-name='pidail_env_step_discrete' filepath='/work/wt-abi/src/capi/env_api.cpp' line='87' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_step_discrete'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='87' column='1'/>
      <parameter type-id='type-id-6' name='action' filepath='/work/wt-abi/src/capi/env_api.cpp' line='87' column='1'/>
      <parameter type-id='type-id-61' name='obs_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='87' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='87' column='1'/>
      <parameter type-id='type-id-124' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='88' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_get_state' mangled-name='pidail_env_get_state' filepath='/work/wt-abi/src/capi/env_api.cpp' line='95' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_get_state'>
      <parameter type-id='type-id-117' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='95' column='1'/>
      <parameter type-id='type-id-60' name='state_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='95' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='95' column='1'/>
      <parameter type-id='type-id-127' name='len_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='96' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_set_state' mangled-name='pidail_env_set_state' filepath='/work/wt-abi/src/capi/env_api.cpp' line='109' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_set_state'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='109' column='1'/>
      <parameter type-id='type-id-33' name='state' filepath='/work/wt-abi/src/capi/env_api.cpp' line='109' column='1'/>
      <parameter type-id='type-id-44' name='len' filepath='/work/wt-abi/src/capi/env_api.cpp' line='109' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_render' mangled-name='pidail_env_render' filepath='/work/wt-abi/src/capi/env_api.cpp' line='117' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_render'>
      <parameter type-id='type-id-117' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='117' column='1'/>
      <parameter type-id='type-id-131' name='rgb_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='117' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='117' column='1'/>
      <parameter type-id='type-id-6' name='width' filepath='/work/wt-abi/src/capi/env_api.cpp' line='117' column='1'/>
      <parameter type-id='type-id-6' name='height' filepath='/work/wt-abi/src/capi/env_api.cpp' line='118' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_env_free' mangled-name='pidail_env_free' filepath='/work/wt-abi/src/capi/env_api.cpp' line='134' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_free'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/env_api.cpp' line='134' column='1'/>
      <return type-id='type-id-11'/>
    </function-decl>
    <function-decl name='pidail_env_create_custom' mangled-name='pidail_env_create_custom' filepath='/work/wt-abi/src/capi/env_api.cpp' line='138' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_env_create_custom'>
      <parameter type-id='type-id-119' name='callbacks' filepath='/work/wt-abi/src/capi/env_api.cpp' line='138' column='1'/>
      <parameter type-id='type-id-122' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='138' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_vec_env_make' mangled-name='pidail_vec_env_make' filepath='/work/wt-abi/src/capi/env_api.cpp' line='152' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_make'>
      <parameter type-id='type-id-10' name='id' filepath='/work/wt-abi/src/capi/env_api.cpp' line='152' column='1'/>
      <parameter type-id='type-id-10' name='options' filepath='/work/wt-abi/src/capi/env_api.cpp' line='152' column='1'/>
      <parameter type-id='type-id-6' name='n' filepath='/work/wt-abi/src/capi/env_api.cpp' line='152' column='1'/>
      <parameter type-id='type-id-6' name='threads' filepath='/work/wt-abi/src/capi/env_api.cpp' line='152' column='1'/>
      <parameter type-id='type-id-126' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='153' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_vec_env_size' mangled-name='pidail_vec_env_size' filepath='/work/wt-abi/src/capi/env_api.cpp' line='167' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_size'>
      <parameter type-id='type-id-121' name='v' filepath='/work/wt-abi/src/capi/env_api.cpp' line='167' column='1'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='pidail_vec_env_observation_space' mangled-name='pidail_vec_env_observation_space' filepath='/work/wt-abi/src/capi/env_api.cpp' line='171' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_observation_space'>
      <parameter type-id='type-id-121' name='v' filepath='/work/wt-abi/src/capi/env_api.cpp' line='171' column='1'/>
      <parameter type-id='type-id-123' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='171' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_vec_env_action_space' mangled-name='pidail_vec_env_action_space' filepath='/work/wt-abi/src/capi/env_api.cpp' line='178' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_action_space'>
      <parameter type-id='type-id-121' name='v' filepath='/work/wt-abi/src/capi/env_api.cpp' line='178' column='1'/>
      <parameter type-id='type-id-123' name='out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='178' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_vec_env_reset' mangled-name='pidail_vec_env_reset' filepath='/work/wt-abi/src/capi/env_api.cpp' line='185' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_reset'>
      <parameter type-id='type-id-125' name='v' filepath='/work/wt-abi/src/capi/env_api.cpp' line='185' column='1'/>
      <parameter type-id='type-id-25' name='seed' filepath='/work/wt-abi/src/capi/env_api.cpp' line='185' column='1'/>
      <parameter type-id='type-id-61' name='obs_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='185' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='185' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_vec_env_step' mangled-name='pidail_vec_env_step' filepath='/work/wt-abi/src/capi/env_api.cpp' line='197' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_step'>
      <parameter type-id='type-id-125' name='v' filepath='/work/wt-abi/src/capi/env_api.cpp' line='197' column='1'/>
      <parameter type-id='type-id-28' name='actions' filepath='/work/wt-abi/src/capi/env_api.cpp' line='197' column='1'/>
      <parameter type-id='type-id-44' name='actions_len' filepath='/work/wt-abi/src/capi/env_api.cpp' line='197' column='1'/>
      <parameter type-id='type-id-61' name='obs_out' filepath='/work/wt-abi/src/capi/env_api.cpp' line='198' column='1'/>
      <parameter type-id='type-id-44' name='obs_capacity' filepath='/work/wt-abi/src/capi/env_api.cpp' line='198' column='1'/>
      <parameter type-id='type-id-60' name='rewards' filepath='/work/wt-abi/src/capi/env_api.cpp' line='198' column='1'/>
      <parameter type-id='type-id-131' name='terminated' filepath='/work/wt-abi/src/capi/env_api.cpp' line='198' column='1'/>
      <parameter type-id='type-id-131' name='truncated' filepath='/work/wt-abi/src/capi/env_api.cpp' line='199' column='1'/>
      <parameter type-id='type-id-44' name='n' filepath='/work/wt-abi/src/capi/env_api.cpp' line='199' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_vec_env_free' mangled-name='pidail_vec_env_free' filepath='/work/wt-abi/src/capi/env_api.cpp' line='221' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_vec_env_free'>
      <parameter type-id='type-id-125' name='v' filepath='/work/wt-abi/src/capi/env_api.cpp' line='221' column='1'/>
      <return type-id='type-id-11'/>
    </function-decl>
    <class-decl name='pidail_vec_env' is-struct='yes' visibility='default' filepath='/work/wt-abi/src/capi/handles.hpp' line='39' column='1' is-declaration-only='yes' id='type-id-114'/>
    <function-type size-in-bits='64' id='type-id-128'>
      <parameter type-id='type-id-24'/>
      <parameter type-id='type-id-28'/>
      <parameter type-id='type-id-61'/>
      <parameter type-id='type-id-124'/>
      <return type-id='type-id-7'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-129'>
      <parameter type-id='type-id-24'/>
      <parameter type-id='type-id-25'/>
      <parameter type-id='type-id-61'/>
      <return type-id='type-id-7'/>
    </function-type>
    <function-type size-in-bits='64' id='type-id-132'>
      <parameter type-id='type-id-24'/>
      <return type-id='type-id-11'/>
    </function-type>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/experiment_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <function-decl name='pidail_experiment_check' mangled-name='pidail_experiment_check' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='16' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_experiment_check'>
      <parameter type-id='type-id-10' name='config_json' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='16' column='1'/>
      <parameter type-id='type-id-10' name='source' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='16' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_experiment_run' mangled-name='pidail_experiment_run' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='24' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_experiment_run'>
      <parameter type-id='type-id-10' name='config_json' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='24' column='1'/>
      <parameter type-id='type-id-10' name='source' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='24' column='1'/>
      <parameter type-id='type-id-10' name='output_dir' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='24' column='1'/>
      <parameter type-id='type-id-23' name='progress' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='25' column='1'/>
      <parameter type-id='type-id-24' name='user_data' filepath='/work/wt-abi/src/capi/experiment_api.cpp' line='25' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/learn_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <enum-decl name='pidail_activation' filepath='/work/wt-abi/include/pidail/learn.h' line='29' column='1' id='type-id-133'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_ACTIVATION_TANH' value='0'/>
      <enumerator name='PIDAIL_ACTIVATION_RELU' value='1'/>
    </enum-decl>
    <array-type-def dimensions='1' type-id='type-id-6' size-in-bits='256' id='type-id-134'>
      <subrange length='8' type-id='type-id-35' id='type-id-135'/>
    </array-type-def>
    <class-decl name='pidail_bc_def' size-in-bits='1216' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='56' column='1' id='type-id-136'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='57' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='network' type-id='type-id-137' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='58' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='352'>
        <var-decl name='epochs' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='59' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='batch_size' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='60' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='optimizer' type-id='type-id-138' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='61' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='ent_weight' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='62' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='l2_weight' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='63' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='normalize_observations' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='64' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='768'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='66' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='eval' type-id='type-id-139' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='67' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1088'>
        <var-decl name='progress' type-id='type-id-23' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='68' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1152'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='70' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_dqfd_def' size-in-bits='2304' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='176' column='1' id='type-id-140'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='177' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='off_policy' type-id='type-id-141' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='178' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1408'>
        <var-decl name='dueling' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='182' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1472'>
        <var-decl name='pretrain_steps' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='183' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1536'>
        <var-decl name='n_step' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='184' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1600'>
        <var-decl name='margin' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='185' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1664'>
        <var-decl name='lambda_n' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='186' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1728'>
        <var-decl name='lambda_e' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='187' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1792'>
        <var-decl name='lambda_l2' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='188' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1856'>
        <var-decl name='per_alpha' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='189' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1920'>
        <var-decl name='per_beta0' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='190' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1984'>
        <var-decl name='per_eps' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='191' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2048'>
        <var-decl name='demo_bonus' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='192' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2112'>
        <var-decl name='epsilon_start' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='193' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2176'>
        <var-decl name='epsilon_end' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='194' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='2240'>
        <var-decl name='epsilon_decay_steps' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='195' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_eval_def' size-in-bits='256' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='42' column='1' id='type-id-142'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='env' type-id='type-id-99' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='43' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='episodes' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='44' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='every' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='45' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='46' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_network_def' size-in-bits='320' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='35' column='1' id='type-id-143'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='n_hidden' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='36' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='hidden' type-id='type-id-134' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='37' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='288'>
        <var-decl name='activation' type-id='type-id-144' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='38' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_off_policy_def' size-in-bits='1344' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='155' column='1' id='type-id-145'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='network' type-id='type-id-137' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='156' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='optimizer' type-id='type-id-138' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='157' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='replay' type-id='type-id-146' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='158' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='target' type-id='type-id-147' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='159' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='schedule' type-id='type-id-148' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='160' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='832'>
        <var-decl name='gamma' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='161' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='896'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='162' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='960'>
        <var-decl name='eval' type-id='type-id-139' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='163' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1216'>
        <var-decl name='progress' type-id='type-id-23' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='165' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1280'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='167' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_optimizer_def' size-in-bits='128' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='50' column='1' id='type-id-149'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='learning_rate' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='51' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='max_grad_norm' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='52' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_replay_def' size-in-bits='128' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='133' column='1' id='type-id-150'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='buffer_size' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='134' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='batch_size' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='135' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_schedule_def' size-in-bits='128' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='145' column='1' id='type-id-151'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='total_steps' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='146' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='train_every' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='147' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_sqil_def' size-in-bits='1472' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='226' column='1' id='type-id-152'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='227' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='off_policy' type-id='type-id-141' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='228' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='1408'>
        <var-decl name='temperature' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='230' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_tabular_def' size-in-bits='512' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='93' column='1' id='type-id-153'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='94' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='grid_bins' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='95' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='learning_rate' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='98' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='gamma' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='99' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='epsilon' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='100' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='q_steps' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='101' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='102' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='progress' type-id='type-id-23' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='103' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='104' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_target_def' size-in-bits='128' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='139' column='1' id='type-id-154'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='update_every' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='140' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='tau' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/learn.h' line='141' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='pidail_activation' type-id='type-id-133' filepath='/work/wt-abi/include/pidail/learn.h' line='32' column='1' id='type-id-144'/>
    <typedef-decl name='pidail_bc_def' type-id='type-id-136' filepath='/work/wt-abi/include/pidail/learn.h' line='71' column='1' id='type-id-155'/>
    <typedef-decl name='pidail_dqfd_def' type-id='type-id-140' filepath='/work/wt-abi/include/pidail/learn.h' line='196' column='1' id='type-id-156'/>
    <typedef-decl name='pidail_eval_def' type-id='type-id-142' filepath='/work/wt-abi/include/pidail/learn.h' line='47' column='1' id='type-id-139'/>
    <typedef-decl name='pidail_network_def' type-id='type-id-143' filepath='/work/wt-abi/include/pidail/learn.h' line='39' column='1' id='type-id-137'/>
    <typedef-decl name='pidail_off_policy_def' type-id='type-id-145' filepath='/work/wt-abi/include/pidail/learn.h' line='168' column='1' id='type-id-141'/>
    <typedef-decl name='pidail_optimizer_def' type-id='type-id-149' filepath='/work/wt-abi/include/pidail/learn.h' line='53' column='1' id='type-id-138'/>
    <typedef-decl name='pidail_replay_def' type-id='type-id-150' filepath='/work/wt-abi/include/pidail/learn.h' line='136' column='1' id='type-id-146'/>
    <typedef-decl name='pidail_schedule_def' type-id='type-id-151' filepath='/work/wt-abi/include/pidail/learn.h' line='148' column='1' id='type-id-148'/>
    <typedef-decl name='pidail_sqil_def' type-id='type-id-152' filepath='/work/wt-abi/include/pidail/learn.h' line='232' column='1' id='type-id-157'/>
    <typedef-decl name='pidail_tabular_def' type-id='type-id-153' filepath='/work/wt-abi/include/pidail/learn.h' line='105' column='1' id='type-id-158'/>
    <typedef-decl name='pidail_target_def' type-id='type-id-154' filepath='/work/wt-abi/include/pidail/learn.h' line='142' column='1' id='type-id-147'/>
    <qualified-type-def type-id='type-id-155' const='yes' id='type-id-159'/>
    <pointer-type-def type-id='type-id-159' size-in-bits='64' id='type-id-160'/>
    <qualified-type-def type-id='type-id-156' const='yes' id='type-id-161'/>
    <pointer-type-def type-id='type-id-161' size-in-bits='64' id='type-id-162'/>
    <qualified-type-def type-id='type-id-157' const='yes' id='type-id-163'/>
    <pointer-type-def type-id='type-id-163' size-in-bits='64' id='type-id-164'/>
    <qualified-type-def type-id='type-id-158' const='yes' id='type-id-165'/>
    <pointer-type-def type-id='type-id-165' size-in-bits='64' id='type-id-166'/>
    <pointer-type-def type-id='type-id-155' size-in-bits='64' id='type-id-167'/>
    <pointer-type-def type-id='type-id-156' size-in-bits='64' id='type-id-168'/>
    <pointer-type-def type-id='type-id-157' size-in-bits='64' id='type-id-169'/>
    <pointer-type-def type-id='type-id-158' size-in-bits='64' id='type-id-170'/>
    <function-decl name='pidail_bc_def_init' mangled-name='pidail_bc_def_init' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='238' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_bc_def_init'>
      <parameter type-id='type-id-167' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='238' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='238' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_tabular_def_init' mangled-name='pidail_tabular_def_init' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='239' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_tabular_def_init'>
      <parameter type-id='type-id-170' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='239' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='239' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dqfd_def_init' mangled-name='pidail_dqfd_def_init' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='240' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dqfd_def_init'>
      <parameter type-id='type-id-168' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='240' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='240' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_sqil_def_init' mangled-name='pidail_sqil_def_init' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='241' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_sqil_def_init'>
      <parameter type-id='type-id-169' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='241' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='241' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_bc_train' mangled-name='pidail_bc_train' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='245' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_bc_train'>
      <parameter type-id='type-id-86' name='demos' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='245' column='1'/>
      <parameter type-id='type-id-160' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='245' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='245' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dqfd_train' mangled-name='pidail_dqfd_train' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='257' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dqfd_train'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='257' column='1'/>
      <parameter type-id='type-id-86' name='demos' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='257' column='1'/>
      <parameter type-id='type-id-162' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='257' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='258' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_dqfd_train_vec' mangled-name='pidail_dqfd_train_vec' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='267' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_dqfd_train_vec'>
      <parameter type-id='type-id-125' name='env' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='267' column='1'/>
      <parameter type-id='type-id-86' name='demos' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='267' column='1'/>
      <parameter type-id='type-id-162' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='268' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='268' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_sqil_train' mangled-name='pidail_sqil_train' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='277' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_sqil_train'>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='277' column='1'/>
      <parameter type-id='type-id-86' name='demos' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='277' column='1'/>
      <parameter type-id='type-id-164' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='277' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='278' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_sqil_train_vec' mangled-name='pidail_sqil_train_vec' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='288' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_sqil_train_vec'>
      <parameter type-id='type-id-125' name='env' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='288' column='1'/>
      <parameter type-id='type-id-86' name='demos' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='288' column='1'/>
      <parameter type-id='type-id-164' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='289' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='289' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_tabular_train' mangled-name='pidail_tabular_train' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='299' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_tabular_train'>
      <parameter type-id='type-id-86' name='demos' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='299' column='1'/>
      <parameter type-id='type-id-53' name='states' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='299' column='1'/>
      <parameter type-id='type-id-166' name='def' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='300' column='1'/>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='300' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/learn_api.cpp' line='300' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/policy_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <class-decl name='pidail_eval_result' size-in-bits='320' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='123' column='1' id='type-id-171'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='124' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='episodes' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='125' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='mean_return' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='126' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='std_return' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='127' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='stderr_return' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='128' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='mean_length' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='129' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_policy_callbacks' size-in-bits='512' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='97' column='1' id='type-id-172'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='98' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='obs_dim' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='99' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='action_space' type-id='type-id-105' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='100' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='act' type-id='type-id-173' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='104' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='destroy' type-id='type-id-108' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='105' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/policy.h' line='106' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='pidail_eval_result' type-id='type-id-171' filepath='/work/wt-abi/include/pidail/policy.h' line='130' column='1' id='type-id-174'/>
    <typedef-decl name='pidail_policy_callbacks' type-id='type-id-172' filepath='/work/wt-abi/include/pidail/policy.h' line='107' column='1' id='type-id-175'/>
    <qualified-type-def type-id='type-id-175' const='yes' id='type-id-176'/>
    <pointer-type-def type-id='type-id-176' size-in-bits='64' id='type-id-177'/>
    <pointer-type-def type-id='type-id-174' size-in-bits='64' id='type-id-178'/>
    <pointer-type-def type-id='type-id-179' size-in-bits='64' id='type-id-173'/>
    <function-decl name='pidail_policy_observation_dim' mangled-name='pidail_policy_observation_dim' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='45' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_observation_dim'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='45' column='1'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='pidail_policy_action_space' mangled-name='pidail_policy_action_space' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='49' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_action_space'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='49' column='1'/>
      <parameter type-id='type-id-123' name='out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='49' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_policy_act' mangled-name='pidail_policy_act' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='53' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_act'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='53' column='1'/>
      <parameter type-id='type-id-28' name='obs' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='53' column='1'/>
      <parameter type-id='type-id-44' name='obs_len' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='53' column='1'/>
      <parameter type-id='type-id-61' name='action_out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='53' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='54' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_policy_act_discrete' mangled-name='pidail_policy_act_discrete' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='65' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_act_discrete'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='65' column='1'/>
      <parameter type-id='type-id-28' name='obs' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='65' column='1'/>
      <parameter type-id='type-id-44' name='obs_len' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='65' column='1'/>
      <parameter type-id='type-id-62' name='action_out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='66' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_policy_act_batch' mangled-name='pidail_policy_act_batch' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='79' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_act_batch'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='79' column='1'/>
      <parameter type-id='type-id-57' name='obs' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='79' column='1'/>
      <parameter type-id='type-id-61' name='actions_out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='80' column='1'/>
      <parameter type-id='type-id-44' name='capacity' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='80' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_policy_save' mangled-name='pidail_policy_save' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='98' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_save'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='98' column='1'/>
      <parameter type-id='type-id-10' name='path' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='98' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_policy_load' mangled-name='pidail_policy_load' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='106' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_load'>
      <parameter type-id='type-id-10' name='path' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='106' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='106' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_policy_free' mangled-name='pidail_policy_free' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='115' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_free'>
      <parameter type-id='type-id-101' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='115' column='1'/>
      <return type-id='type-id-11'/>
    </function-decl>
    <function-decl name='pidail_policy_create_custom' mangled-name='pidail_policy_create_custom' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='119' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_policy_create_custom'>
      <parameter type-id='type-id-177' name='callbacks' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='119' column='1'/>
      <parameter type-id='type-id-102' name='out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='119' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_evaluate' mangled-name='pidail_evaluate' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='133' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_evaluate'>
      <parameter type-id='type-id-98' name='p' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='133' column='1'/>
      <parameter type-id='type-id-99' name='env' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='133' column='1'/>
      <parameter type-id='type-id-6' name='episodes' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='133' column='1'/>
      <parameter type-id='type-id-25' name='seed' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='133' column='1'/>
      <parameter type-id='type-id-178' name='out' filepath='/work/wt-abi/src/capi/policy_api.cpp' line='134' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-type size-in-bits='64' id='type-id-179'>
      <parameter type-id='type-id-24'/>
      <parameter type-id='type-id-28'/>
      <parameter type-id='type-id-61'/>
      <return type-id='type-id-7'/>
    </function-type>
  </abi-instr>
  <abi-instr address-size='64' path='/work/wt-abi/src/capi/prune_api.cpp' comp-dir-path='/tmp/abi-build' language='LANG_C_plus_plus_14'>
    <enum-decl name='pidail_dispersion' filepath='/work/wt-abi/include/pidail/prune.h' line='33' column='1' id='type-id-180'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_DISPERSION_VARIANCE' value='0'/>
      <enumerator name='PIDAIL_DISPERSION_ENTROPY' value='1'/>
    </enum-decl>
    <enum-decl name='pidail_group_decision' filepath='/work/wt-abi/include/pidail/prune.h' line='105' column='1' id='type-id-181'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_GROUP_KEPT' value='0'/>
      <enumerator name='PIDAIL_GROUP_REMOVED' value='1'/>
      <enumerator name='PIDAIL_GROUP_THINNED' value='2'/>
      <enumerator name='PIDAIL_GROUP_TOO_SMALL' value='3'/>
      <enumerator name='PIDAIL_GROUP_EMPTY' value='4'/>
    </enum-decl>
    <enum-decl name='pidail_prune_method' filepath='/work/wt-abi/include/pidail/prune.h' line='25' column='1' id='type-id-182'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_PRUNE_GROUP_DISPERSION' value='0'/>
      <enumerator name='PIDAIL_PRUNE_OUTCOME_DISPERSION' value='1'/>
      <enumerator name='PIDAIL_PRUNE_ACTION_VALUE' value='2'/>
      <enumerator name='PIDAIL_PRUNE_ACTION_FREQUENCY' value='3'/>
    </enum-decl>
    <enum-decl name='pidail_threshold' filepath='/work/wt-abi/include/pidail/prune.h' line='47' column='1' id='type-id-183'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_THRESHOLD_PERCENTILE' value='0'/>
      <enumerator name='PIDAIL_THRESHOLD_OTSU' value='1'/>
    </enum-decl>
    <enum-decl name='pidail_value_source' filepath='/work/wt-abi/include/pidail/prune.h' line='39' column='1' id='type-id-184'>
      <underlying-type type-id='type-id-15'/>
      <enumerator name='PIDAIL_VALUE_RETURNS' value='0'/>
      <enumerator name='PIDAIL_VALUE_FITTED_Q' value='1'/>
    </enum-decl>
    <class-decl name='pidail_prune_def' size-in-bits='832' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='74' column='1' id='type-id-185'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='75' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='32'>
        <var-decl name='method' type-id='type-id-186' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='76' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='measure' type-id='type-id-187' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='77' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='96'>
        <var-decl name='threshold' type-id='type-id-188' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='78' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='remove_above_percentile' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='79' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='keep_percent' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='82' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='gate_percentile' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='87' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='horizon' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='90' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='352'>
        <var-decl name='min_group_size' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='91' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='value_source' type-id='type-id-189' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='93' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='gamma' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='94' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='512'>
        <var-decl name='seed' type-id='type-id-25' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='96' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='576'>
        <var-decl name='fitted_q_steps' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='97' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='640'>
        <var-decl name='threads' type-id='type-id-6' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='99' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='704'>
        <var-decl name='progress' type-id='type-id-23' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='100' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='768'>
        <var-decl name='user_data' type-id='type-id-24' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='101' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_prune_group' size-in-bits='384' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='114' column='1' id='type-id-190'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='115' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='size' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='116' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='kept' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='117' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='score' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='118' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='pruned' type-id='type-id-12' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='120' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='288'>
        <var-decl name='decision' type-id='type-id-191' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='121' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='cut' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='122' column='1'/>
      </data-member>
    </class-decl>
    <class-decl name='pidail_prune_quality' size-in-bits='512' is-struct='yes' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='129' column='1' id='type-id-192'>
      <data-member access='public' layout-offset-in-bits='0'>
        <var-decl name='struct_size' type-id='type-id-8' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='130' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='64'>
        <var-decl name='true_pos' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='131' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='128'>
        <var-decl name='false_pos' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='132' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='192'>
        <var-decl name='true_neg' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='133' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='256'>
        <var-decl name='false_neg' type-id='type-id-30' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='134' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='320'>
        <var-decl name='precision' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='135' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='384'>
        <var-decl name='recall' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='136' column='1'/>
      </data-member>
      <data-member access='public' layout-offset-in-bits='448'>
        <var-decl name='f1' type-id='type-id-13' visibility='default' filepath='/work/wt-abi/include/pidail/prune.h' line='137' column='1'/>
      </data-member>
    </class-decl>
    <typedef-decl name='__uint8_t' type-id='type-id-193' filepath='/usr/include/x86_64-linux-gnu/bits/types.h' line='38' column='1' id='type-id-194'/>
    <typedef-decl name='pidail_dataset' type-id='type-id-195' filepath='/work/wt-abi/include/pidail/dataset.h' line='29' column='1' id='type-id-196'/>
    <typedef-decl name='pidail_dispersion' type-id='type-id-180' filepath='/work/wt-abi/include/pidail/prune.h' line='36' column='1' id='type-id-187'/>
    <typedef-decl name='pidail_group_decision' type-id='type-id-181' filepath='/work/wt-abi/include/pidail/prune.h' line='111' column='1' id='type-id-191'/>
    <typedef-decl name='pidail_prune_def' type-id='type-id-185' filepath='/work/wt-abi/include/pidail/prune.h' line='102' column='1' id='type-id-197'/>
    <typedef-decl name='pidail_prune_group' type-id='type-id-190' filepath='/work/wt-abi/include/pidail/prune.h' line='126' column='1' id='type-id-198'/>
    <typedef-decl name='pidail_prune_method' type-id='type-id-182' filepath='/work/wt-abi/include/pidail/prune.h' line='30' column='1' id='type-id-186'/>
    <typedef-decl name='pidail_prune_quality' type-id='type-id-192' filepath='/work/wt-abi/include/pidail/prune.h' line='138' column='1' id='type-id-199'/>
    <typedef-decl name='pidail_prune_report' type-id='type-id-200' filepath='/work/wt-abi/include/pidail/prune.h' line='141' column='1' id='type-id-201'/>
    <typedef-decl name='pidail_threshold' type-id='type-id-183' filepath='/work/wt-abi/include/pidail/prune.h' line='52' column='1' id='type-id-188'/>
    <typedef-decl name='pidail_value_source' type-id='type-id-184' filepath='/work/wt-abi/include/pidail/prune.h' line='44' column='1' id='type-id-189'/>
    <typedef-decl name='uint8_t' type-id='type-id-194' filepath='/usr/include/x86_64-linux-gnu/bits/stdint-uintn.h' line='24' column='1' id='type-id-130'/>
    <type-decl name='unsigned char' size-in-bits='8' id='type-id-193'/>
    <qualified-type-def type-id='type-id-196' const='yes' id='type-id-202'/>
    <pointer-type-def type-id='type-id-202' size-in-bits='64' id='type-id-86'/>
    <qualified-type-def type-id='type-id-197' const='yes' id='type-id-203'/>
    <pointer-type-def type-id='type-id-203' size-in-bits='64' id='type-id-204'/>
    <qualified-type-def type-id='type-id-201' const='yes' id='type-id-205'/>
    <pointer-type-def type-id='type-id-205' size-in-bits='64' id='type-id-206'/>
    <qualified-type-def type-id='type-id-130' const='yes' id='type-id-207'/>
    <pointer-type-def type-id='type-id-207' size-in-bits='64' id='type-id-74'/>
    <pointer-type-def type-id='type-id-196' size-in-bits='64' id='type-id-85'/>
    <pointer-type-def type-id='type-id-85' size-in-bits='64' id='type-id-84'/>
    <pointer-type-def type-id='type-id-197' size-in-bits='64' id='type-id-208'/>
    <pointer-type-def type-id='type-id-198' size-in-bits='64' id='type-id-209'/>
    <pointer-type-def type-id='type-id-199' size-in-bits='64' id='type-id-210'/>
    <pointer-type-def type-id='type-id-201' size-in-bits='64' id='type-id-211'/>
    <pointer-type-def type-id='type-id-211' size-in-bits='64' id='type-id-212'/>
    <class-decl name='pidail_dataset' is-struct='yes' visibility='default' filepath='/work/wt-abi/src/capi/handles.hpp' line='9' column='1' is-declaration-only='yes' id='type-id-195'/>
    <class-decl name='pidail_prune_report' is-struct='yes' visibility='default' filepath='/work/wt-abi/src/capi/handles.hpp' line='25' column='1' is-declaration-only='yes' id='type-id-200'/>
    <function-decl name='pidail_prune_def_init' mangled-name='pidail_prune_def_init' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='135' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_def_init'>
      <parameter type-id='type-id-208' name='def' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='135' column='1'/>
      <parameter type-id='type-id-44' name='size' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='135' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_prune' mangled-name='pidail_prune' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='139' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='139' column='1'/>
      <parameter type-id='type-id-49' name='labels' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='139' column='1'/>
      <parameter type-id='type-id-44' name='n' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='139' column='1'/>
      <parameter type-id='type-id-204' name='def' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='140' column='1'/>
      <parameter type-id='type-id-212' name='out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='140' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_prune_report_keep' mangled-name='pidail_prune_report_keep' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='150' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_keep'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='150' column='1'/>
      <return type-id='type-id-74'/>
    </function-decl>
    <function-decl name='pidail_prune_report_size' mangled-name='pidail_prune_report_size' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='154' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_size'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='154' column='1'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='pidail_prune_report_kept' mangled-name='pidail_prune_report_kept' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='158' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_kept'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='158' column='1'/>
      <return type-id='type-id-30'/>
    </function-decl>
    <function-decl name='pidail_prune_report_group_count' mangled-name='pidail_prune_report_group_count' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='162' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_group_count'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='162' column='1'/>
      <return type-id='type-id-6'/>
    </function-decl>
    <function-decl name='pidail_prune_report_threshold' mangled-name='pidail_prune_report_threshold' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='166' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_threshold'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='166' column='1'/>
      <return type-id='type-id-13'/>
    </function-decl>
    <function-decl name='pidail_prune_report_group' mangled-name='pidail_prune_report_group' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='170' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_group'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='170' column='1'/>
      <parameter type-id='type-id-6' name='g' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='170' column='1'/>
      <parameter type-id='type-id-209' name='out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='170' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_prune_report_quality' mangled-name='pidail_prune_report_quality' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='191' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_quality'>
      <parameter type-id='type-id-206' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='191' column='1'/>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='191' column='1'/>
      <parameter type-id='type-id-210' name='out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='192' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_prune_report_free' mangled-name='pidail_prune_report_free' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='211' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_report_free'>
      <parameter type-id='type-id-211' name='r' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='211' column='1'/>
      <return type-id='type-id-11'/>
    </function-decl>
    <function-decl name='pidail_prune_with_kmeans' mangled-name='pidail_prune_with_kmeans' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='215' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_with_kmeans'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='215' column='1'/>
      <parameter type-id='type-id-55' name='kmeans' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='215' column='1'/>
      <parameter type-id='type-id-204' name='prune' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='216' column='1'/>
      <parameter type-id='type-id-84' name='pruned_out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='216' column='1'/>
      <parameter type-id='type-id-212' name='report_out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='217' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
    <function-decl name='pidail_prune_with_agglomerative' mangled-name='pidail_prune_with_agglomerative' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='237' column='1' visibility='default' binding='global' size-in-bits='64' elf-symbol-id='pidail_prune_with_agglomerative'>
      <parameter type-id='type-id-86' name='ds' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='237' column='1'/>
      <parameter type-id='type-id-51' name='agglomerative' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='238' column='1'/>
      <parameter type-id='type-id-204' name='prune' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='239' column='1'/>
      <parameter type-id='type-id-84' name='pruned_out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='239' column='1'/>
      <parameter type-id='type-id-212' name='report_out' filepath='/work/wt-abi/src/capi/prune_api.cpp' line='240' column='1'/>
      <return type-id='type-id-7'/>
    </function-decl>
  </abi-instr>
</abi-corpus>
