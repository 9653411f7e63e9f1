%YAML:1.0
---
orchard_bench_forest:
   format_version: 1
   cell_px: 4
   use_depth: 1
   features:
      - chroma_r
      - chroma_g
      - excess_green
      - brightness
      - luma_std
      - grad_x
      - grad_y
      - ctx_chroma_r
      - ctx_chroma_g
      - ctx_excess_green
      - ctx_brightness
      - row
      - depth_m
      - depth_valid
      - depth_height
   classes:
      - obstacle
      - traversable
      - background
forest:
   format: 3
   is_classifier: 1
   var_all: 16
   var_count: 15
   ord_var_count: 15
   cat_var_count: 1
   training_params:
      use_surrogates: 0
      max_categories: 3
      regression_accuracy: 0.
      max_depth: 10
      min_sample_count: 4
      cross_validation_folds: 0
      nactive_vars: 0
   global_var_idx: 1
   var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14 ]
   var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 ]
   cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
   class_labels: [ 0, 1, 2 ]
   missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0. ]
   oob_error: 0.
   ntrees: 8
   trees:
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.0454585937500000e+04,
                      le:1.1327418684959412e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.8910093750000000e+04,
                      le:4.1519072651863098e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.6878941406250000e+04,
                      le:3.3025574684143066e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.9000589843750000e+04,
                      le:1.1937417834997177e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7804626464843750e+03,
                      le:4.0807503461837769e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.7736666259765625e+03,
                      le:1.1474673449993134e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:13., le:1.0543300211429596e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.8517289062500000e+04,
                      le:2.1178138256072998e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:38694., le:1.2111927568912506e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.3281060791015625e+02,
                      le:4.2401961982250214e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.5496031188964844e+02,
                      le:4.0432226657867432e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.4225514221191406e+02,
                      le:3.7429982423782349e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.3933332824707031e+02,
                      le:7.6499998569488525e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.5999999046325684e+00,
                      le:5.1999998092651367e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.3333333969116211e+01,
                      le:8.2107847556471825e-03 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:15., le:3.4143868088722229e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.1154782867431641e+02,
                      le:4.8500001430511475e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.5125000000000000e+01,
                      le:3.7999999523162842e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.4142857551574707e+01,
                      le:3.8240957260131836e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.6095237731933594e+01,
                      le:3.6507672071456909e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6125000000000000e+01,
                      le:4.3382354080677032e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.8418652343750000e+04,
                      le:1.0842926800251007e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.7809777343750000e+04,
                      le:4.2888462543487549e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.3718786132812500e+04,
                      le:2.8502452373504639e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.4215014648437500e+02,
                      le:3.9933808147907257e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3547530273437500e+04,
                      le:3.2175290584564209e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.4653396484375000e+04,
                      le:1.2218137085437775e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.4575253906250000e+04,
                      le:3.8078588247299194e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.1525292205810547e+02,
                      le:4.0697675943374634e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.6052508544921875e+02,
                      le:4.0395942330360413e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.0938250732421875e+02,
                      le:3.8817709684371948e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.1571428298950195e+01,
                      le:2.3999999463558197e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6.2363500976562500e+02,
                      le:1.2935343384742737e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:9.9416046142578125e+01,
                      le:1.1825980246067047e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.0099998474121094e+01,
                      le:2.3962417244911194e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.4507247924804688e+01,
                      le:7.3590680956840515e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.5966149902343750e+02,
                      le:3.3794933557510376e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.5514575195312500e+02,
                      le:3.4889972209930420e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.2151510620117188e+02,
                      le:2.6074343919754028e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.7206497192382812e+02,
                      le:3.7487745285034180e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.7302899169921875e+02,
                      le:5.7738566398620605e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.3080281066894531e+02,
                      le:2.9394763708114624e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.9471752166748047e+01,
                      le:3.9721238613128662e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.6178262329101562e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7090777587890625e+02,
                      le:2.1278594434261322e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:13., le:1.0123573243618011e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.6244242858886719e+02,
                      le:1.6632400453090668e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.3118339538574219e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.1485420227050781e+01,
                      le:3.6838583648204803e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.2666667938232422e+01,
                      le:4.6993464231491089e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8981367111206055e+01,
                      le:3.4966850280761719e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7., le:2.9775276780128479e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.7200000762939453e+01,
                      le:2.4498713016510010e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.9486137390136719e+02,
                      le:1.6801470518112183e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:14., le:4.4875513762235641e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.4236167907714844e+02,
                      le:3.4754180908203125e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.5538459777832031e+01,
                      le:2.9185098409652710e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.0817674255371094e+02,
                      le:1.8320126831531525e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.2438417968750000e+03,
                      le:3.4829717874526978e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.8491953125000000e+03,
                      le:3.4036958217620850e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.7484179687500000e+03,
                      le:3.1846156716346741e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.3500065917968750e+03,
                      le:8.5580065846443176e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.0639999389648438e+02,
                      le:3.1641852855682373e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5., le:1.0729607194662094e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.4073538208007812e+02,
                      le:3.6183395981788635e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.0488235473632812e+02,
                      le:4.1819149255752563e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5399999618530273e+01,
                      le:5.5306027643382549e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:5., le:4.8207502365112305e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:7.1045455932617188e+01,
                      le:-4.7987169027328491e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:44., le:3.7500000000000000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.6656918334960938e+02,
                      le:4.0000000596046448e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3804255676269531e+02,
                      le:3.7990198470652103e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.3901428222656250e+02,
                      le:4.1657334566116333e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3822222900390625e+02,
                      le:8.2352936267852783e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:8., le:3.3669608831405640e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.0941177368164062e+01,
                      le:3.5211402177810669e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.2064517974853516e+01,
                      le:1.0978594422340393e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:31., le:2.1531862020492554e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.8104974365234375e+02,
                      le:3.6389999389648438e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.9175027465820312e+02,
                      le:3.4724056720733643e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:18., le:-2.8058302402496338e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.7855194091796875e+02,
                      le:8.2328371703624725e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.8888888359069824e+00,
                      le:7.7676542103290558e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:9., le:9.6875000000000000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.7351202392578125e+02,
                      le:3.3088235650211573e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5., le:3.7836873531341553e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.7041317749023438e+02,
                      le:4.4117649085819721e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:6., le:9.3750000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.6765356445312500e+02,
                      le:4.1605433821678162e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.6000003814697266e+00,
                      le:4.2769610881805420e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4.6130767822265625e+02,
                      le:3.4999999403953552e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.3180087280273438e+02,
                      le:1.0894607752561569e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.1509999847412109e+02,
                      le:4.2937576770782471e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:20., le:3.3606743812561035e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.1137931823730469e+01,
                      le:3.1250000000000000e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0809524536132812e+01,
                      le:1.5654918551445007e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5222222328186035e+01,
                      le:3.5933819413185120e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5.5714287757873535e+00,
                      le:2.2074344754219055e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7., le:7.9779416322708130e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.4596355468750000e+04,
                      le:2.4000000953674316e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.6780820312500000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.6507138671875000e+04,
                      le:3.9243313670158386e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.6415050781250000e+04,
                      le:3.4901958703994751e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.6440636718750000e+04,
                      le:4.7137746214866638e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.6399210937500000e+04,
                      le:1.4301469922065735e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.4067410156250000e+04,
                      le:1.4705881476402283e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.3996144531250000e+04,
                      le:4.0686275810003281e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.3334001953125000e+04,
                      le:1.1025326699018478e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.7201190185546875e+02,
                      le:4.5343139208853245e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.4027397155761719e+01,
                      le:1.5661764144897461e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6., le:4.5000001788139343e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.1199996948242188e+01,
                      le:2.1999999880790710e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.3355888671875000e+03,
                      le:2.1999999880790710e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.2536877441406250e+03,
                      le:6.7631393671035767e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9009411621093750e+03,
                      le:7.8553922474384308e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.6565948486328125e+02,
                      le:5.6004904210567474e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.8969306945800781e+01,
                      le:2.1131405234336853e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2555555343627930e+01,
                      le:3.5785090923309326e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9.0021980285644531e+01,
                      le:3.5896924138069153e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.9957576751708984e+01,
                      le:5.0319261550903320e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.2206897735595703e+01,
                      le:3.6015257239341736e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.6039215087890625e+01,
                      le:9.8080068826675415e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:51., le:3.2524508237838745e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:10., le:2.1880008280277252e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.2310344696044922e+01,
                      le:1.4154411852359772e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.9001243591308594e+01,
                      le:7.9107701778411865e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:35., le:4.7436761856079102e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:23., le:3.1699898838996887e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.4291133117675781e+02,
                      le:4.5818626880645752e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2924615478515625e+02,
                      le:4.4171792268753052e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.2368421173095703e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.5571428298950195e+01,
                      le:1.0588235408067703e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7., le:7.2744444012641907e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.8000001907348633e+00,
                      le:2.1904334425926208e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:8.2500000000000000e+00,
                      le:1.6499999165534973e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7., le:3.0147060751914978e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:26., le:3.7741172313690186e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.9100613403320312e+02,
                      le:2.5643068552017212e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5359826660156250e+02,
                      le:3.0637256801128387e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:21., le:2.8598111867904663e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.3839428710937500e+02,
                      le:3.8064143061637878e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.2852174377441406e+02,
                      le:6.9852946326136589e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.2780389404296875e+02,
                      le:8.9288568496704102e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0818181610107422e+02,
                      le:2.8583067655563354e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:11., le:2.3258113861083984e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.4319999694824219e+01,
                      le:9.0618572235107422e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.2142856597900391e+01,
                      le:3.1154948472976685e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.7380952835083008e+01,
                      le:1.4338235370814800e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5166666984558105e+01,
                      le:1.3982844352722168e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:12., le:7.5000000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.1489913940429688e+02,
                      le:3.8496333360671997e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.9876922607421875e+01,
                      le:4.6072033047676086e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.8111110687255859e+01,
                      le:4.6875000000000000e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.0555557250976562e+01,
                      le:2.9136288166046143e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.1428570747375488e+00,
                      le:2.8932058811187744e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7., le:1.0482025891542435e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.6799999237060547e+01,
                      le:3.0581822991371155e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:10., le:2.2868953645229340e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:276., le:8.6519606411457062e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.1926773437500000e+04,
                      le:1.0934313386678696e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.0519621582031250e+03,
                      le:1.0644140653312206e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.8870383300781250e+03,
                      le:9.3674838542938232e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4053688964843750e+03,
                      le:4.0856912732124329e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3993183593750000e+03,
                      le:4.1213530302047729e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.3901330566406250e+03,
                      le:4.7205775976181030e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.4847020263671875e+03,
                      le:3.0637255404144526e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:11., le:7.8063726425170898e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4789073486328125e+03,
                      le:4.2323547601699829e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:17., le:1.9794218242168427e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.7153846740722656e+01,
                      le:8.2691177725791931e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:13., le:4.3777489662170410e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:5.3286950683593750e+02,
                      le:5.0000000000000000e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.4422729492187500e+02,
                      le:3.9183130860328674e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:44., le:3.9229363203048706e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.5206863403320312e+01,
                      le:4.0086305141448975e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.8285713195800781e+01,
                      le:7.2303921915590763e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7., le:7.4754902161657810e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.7571430206298828e+01,
                      le:3.0244350433349609e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:14., le:7.3161765933036804e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.3147500610351562e+02,
                      le:4.5342594385147095e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.9708888244628906e+02,
                      le:2.8999999165534973e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.8848861694335938e+01,
                      le:1.2622549198567867e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:18., le:9.2460781335830688e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:8., le:2.6999998092651367e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.8424243927001953e+01,
                      le:-7.1701192855834961e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.0281250000000000e+01,
                      le:3.8046655058860779e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.0126983642578125e+01,
                      le:4.4266259670257568e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.4221476745605469e+02,
                      le:3.5968470573425293e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.4461389160156250e+02,
                      le:1.3112745247781277e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5., le:1.3698464259505272e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.4214285278320312e+02,
                      le:8.3359539508819580e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:14., le:9.4305500388145447e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:45., le:-7.2666719555854797e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.9729966796875000e+04,
                      le:3.4092965722084045e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.1213190917968750e+03,
                      le:3.5542717576026917e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.1332550048828125e+03,
                      le:1.0496326535940170e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.8556903076171875e+02,
                      le:7.0999997854232788e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.6126226806640625e+02,
                      le:3.5416670143604279e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.1410986328125000e+02,
                      le:3.7009805440902710e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.9150592041015625e+02,
                      le:6.7000001668930054e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.3885715484619141e+01,
                      le:3.1839650869369507e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.0348968505859375e+01,
                      le:3.8742095232009888e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.5068965911865234e+01,
                      le:8.9746728539466858e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.4109226226806641e+01,
                      le:3.3416986465454102e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.4228823852539062e+02,
                      le:2.8000000119209290e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.2881503295898438e+02,
                      le:2.8826642036437988e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.2809552001953125e+02,
                      le:1.7874184250831604e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.2905389404296875e+02,
                      le:7.4142158031463623e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.8444444656372070e+01,
                      le:4.2016363143920898e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6117647171020508e+01,
                      le:1.1864703893661499e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:17., le:3.0341389775276184e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.4885257568359375e+03,
                      le:3.2999998331069946e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.8325460815429688e+02,
                      le:2.6999998092651367e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:70., le:1.0637255012989044e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.2915138244628906e+02,
                      le:8.3578430116176605e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.8250000000000000e+01,
                      le:3.8020822405815125e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:8., le:7.8799024224281311e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.3190451049804688e+02,
                      le:1.6553676128387451e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:9., le:9.2123832702636719e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.2614286041259766e+02,
                      le:4.2922526597976685e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3373465576171875e+03,
                      le:1.2352941185235977e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.3473244628906250e+03,
                      le:4.2479866743087769e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2108333587646484e+02,
                      le:2.8799019753932953e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:94., le:3.6009752750396729e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2774049072265625e+03,
                      le:7.0051062107086182e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.2734786376953125e+03,
                      le:3.7000000476837158e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.2500000000000000e+00,
                      le:4.4749178923666477e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8272248046875000e+04,
                      le:3.4877449274063110e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8291519531250000e+04,
                      le:8.1985294818878174e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.4612103271484375e+02,
                      le:2.4512028694152832e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.3633268737792969e+02,
                      le:5.1499998569488525e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.8337237548828125e+02,
                      le:3.8838440179824829e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7292968750000000e+02,
                      le:4.0501099824905396e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.5633333206176758e+01,
                      le:1.1462908983230591e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9.0156387329101562e+01,
                      le:1.3131372630596161e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:17., le:3.6567658185958862e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.9025001525878906e+01,
                      le:4.4117649085819721e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.1163427734375000e+02,
                      le:3.8324272632598877e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:7.4371337890625000e+01,
                      le:2.8913750648498535e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.2400001525878906e+01,
                      le:3.8417008519172668e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.2878787994384766e+01,
                      le:3.7608826160430908e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.6345455932617188e+02,
                      le:3.7000000476837158e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.7528961181640625e+01,
                      le:9.0686278417706490e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7882625000000000e+04,
                      le:3.0236929655075073e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7796529296875000e+04,
                      le:8.8031046092510223e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.0055993652343750e+02,
                      le:1.0487718880176544e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.0599998474121094e+01,
                      le:2.8431372717022896e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.8088693237304688e+02,
                      le:5.8542579412460327e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.7413933593750000e+04,
                      le:3.7284559011459351e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.6539605712890625e+02,
                      le:3.9587071537971497e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.7106269531250000e+04,
                      le:7.6593138277530670e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1387110900878906e+02,
                      le:8.2352936267852783e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.7578948974609375e+01,
                      le:4.2922639846801758e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.0914285659790039e+01,
                      le:4.7087499499320984e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.4523811340332031e+01,
                      le:1.3061332702636719e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.9909090042114258e+01,
                      le:1.2216484546661377e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.5111114501953125e+01,
                      le:3.8747608661651611e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4284507751464844e+02,
                      le:3.7536531686782837e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.5357257843017578e+01,
                      le:3.7753266096115112e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.1068965911865234e+01,
                      le:2.7307352423667908e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.7500000000000000e+01,
                      le:4.4108003377914429e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:38., le:3.7325119972229004e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.5859781250000000e+04,
                      le:2.8517156839370728e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.6347863281250000e+04,
                      le:1.8209151923656464e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.3592531250000000e+04,
                      le:8.9828431606292725e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.9293759765625000e+04,
                      le:7.4468955397605896e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.2415826171875000e+04,
                      le:1.1375653743743896e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.9023894531250000e+04,
                      le:3.7622548639774323e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.9014287109375000e+04,
                      le:2.4960941076278687e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.8905064453125000e+04,
                      le:2.3521849513053894e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.8876005859375000e+04,
                      le:1.1153112351894379e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:372., le:1.1263564229011536e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:31., le:3.0641826987266541e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:126., le:1.7558804154396057e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:17., le:3.7000000476837158e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.4391008300781250e+03,
                      le:5.8946080505847931e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3.5267502441406250e+03,
                      le:7.7639088034629822e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3.4265471191406250e+03,
                      le:8.4056165069341660e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.4199101562500000e+03,
                      le:3.8096398115158081e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6431248474121094e+02,
                      le:1.3602941296994686e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9.6000003814697266e+00,
                      le:1.6155228018760681e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5., le:3.5665282607078552e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0508474731445312e+02,
                      le:4.2566007375717163e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1622222137451172e+02,
                      le:3.5985666513442993e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9., le:4.6329957246780396e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.7950497436523438e+02,
                      le:3.4999999403953552e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1655555725097656e+02,
                      le:1.4021310210227966e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9., le:3.8878750801086426e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.7923080444335938e+01,
                      le:4.6542816162109375e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:78., le:6.7946933209896088e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.1960205078125000e+03,
                      le:1.6005437076091766e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.9112368164062500e+03,
                      le:9.9264709278941154e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.4804360351562500e+03,
                      le:3.8075339794158936e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:4.4170883789062500e+03,
                      le:2.7331209182739258e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:4.2180019531250000e+03,
                      le:1.0122549533843994e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1062., le:1.0123366117477417e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:205., le:3.9175692200660706e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:84., le:4.8500001430511475e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.7579287719726562e+02,
                      le:1.1448666453361511e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:4.3501840209960938e+02,
                      le:3.9346885681152344e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.3107998657226562e+02,
                      le:3.1000000238418579e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.6319999694824219e+01,
                      le:4.2451280355453491e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:8.7892860412597656e+01,
                      le:-4.9608123302459717e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.0333332061767578e+01,
                      le:3.6000001430511475e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.0250000000000000e+01,
                      le:3.9569395780563354e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.5107502441406250e+03,
                      le:5.0022619962692261e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.4600996093750000e+03,
                      le:2.6999998092651367e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:7.1016192626953125e+02,
                      le:3.9769250154495239e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.0738665771484375e+02,
                      le:3.8831204175949097e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.0717803955078125e+02,
                      le:1.5368906781077385e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8., le:1.4338236302137375e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:17., le:4.0066230297088623e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.7145825195312500e+02,
                      le:2.6658630371093750e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:8.0874694824218750e+02,
                      le:1.0131372511386871e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0208333587646484e+02,
                      le:3.9665517210960388e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.6013946533203125e+02,
                      le:3.7121438980102539e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.7119863891601562e+02,
                      le:9.0686278417706490e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:334., le:3.6903679370880127e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.2426666259765625e+01,
                      le:4.5518916845321655e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.6264388427734375e+03,
                      le:4.8000001907348633e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5108289794921875e+03,
                      le:1.9240196794271469e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.4760289306640625e+03,
                      le:2.8838354349136353e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:69., le:3.3010539412498474e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:5.4181819915771484e+01,
                      le:2.8999999165534973e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:44., le:3.3428293466567993e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:128., le:5.0083148479461670e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.2286464843750000e+03,
                      le:3.6749979853630066e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.5381723632812500e+03,
                      le:3.8480442762374878e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.4915131835937500e+03,
                      le:3.4702265262603760e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.9143745117187500e+03,
                      le:2.0955882966518402e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.8571479492187500e+03,
                      le:7.2000002861022949e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:4.8431049804687500e+03,
                      le:4.5918467640876770e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.8436523437500000e+03,
                      le:5.0999999046325684e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1561151123046875e+02,
                      le:6.2500000931322575e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2225436401367188e+02,
                      le:3.4916958212852478e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.1706896209716797e+02,
                      le:8.1999999284744263e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:18., le:1.5441177412867546e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.5388702392578125e+02,
                      le:4.5468595623970032e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.5442602539062500e+02,
                      le:8.7999999523162842e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.5559997558593750e+02,
                      le:1.0678104311227798e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.4297760009765625e+01,
                      le:1.4507533982396126e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.2206666564941406e+02,
                      le:-3.8533616065979004e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:30., le:1.5343599021434784e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9.5177101135253906e+01,
                      le:3.8143798708915710e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:13., le:1.9193953275680542e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.4222221374511719e+01,
                      le:3.4642288088798523e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9., le:4.4911536574363708e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.2090600585937500e+03,
                      le:3.7207341194152832e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.2197666015625000e+03,
                      le:3.4272629022598267e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.3305926513671875e+02,
                      le:1.0526562929153442e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.3301492309570312e+02,
                      le:3.4928140044212341e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:134., le:3.7656553089618683e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.2114731445312500e+03,
                      le:3.6900746822357178e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.2002058105468750e+03,
                      le:4.2334914207458496e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.2326672363281250e+03,
                      le:3.8311138749122620e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:36., le:8.9999997615814209e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.2175305175781250e+03,
                      le:3.2681697607040405e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.7495239257812500e+01,
                      le:4.6605408191680908e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:35., le:3.6887254565954208e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:30., le:5.5474758148193359e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7811555480957031e+02,
                      le:1.3680556416511536e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.1335118865966797e+02,
                      le:3.2130937576293945e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.1012500000000000e+02,
                      le:7.8412219882011414e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:6., le:9.6082249656319618e-03 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:8.0380950927734375e+01,
                      le:5.8084374666213989e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:8.2024688720703125e+01,
                      le:2.3321077227592468e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.2912990722656250e+03,
                      le:1.9499999284744263e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.2548532714843750e+03,
                      le:3.7137657403945923e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.7736839294433594e+01,
                      le:4.3275481462478638e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5615385055541992e+01,
                      le:1.2132353149354458e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:13., le:4.5098040252923965e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.1871533203125000e+03,
                      le:3.1999999284744263e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.6704705810546875e+02,
                      le:4.0441178716719151e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.6627586364746094e+02,
                      le:6.4950981177389622e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.0222697753906250e+03,
                      le:1.3183933496475220e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.5857144165039062e+02,
                      le:3.9261627197265625e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.7666666259765625e+03,
                      le:3.7292790412902832e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.7041980468750000e+04,
                      le:3.5452154278755188e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0530953369140625e+03,
                      le:3.0103093385696411e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.0012701416015625e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.7678125000000000e+02,
                      le:4.5220591127872467e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.9555557250976562e+01,
                      le:3.7161034345626831e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9., le:4.5370095968246460e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.3711112976074219e+01,
                      le:7.5245097279548645e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:30., le:3.5934394598007202e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5333333015441895e+01,
                      le:2.0637254416942596e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6., le:1.4142456650733948e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.0791302490234375e+02,
                      le:3.4640070796012878e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.2750671386718750e+02,
                      le:2.7656400203704834e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7., le:3.4079694747924805e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.2687890625000000e+02,
                      le:3.4919190406799316e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.0569201660156250e+02,
                      le:3.4585314989089966e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.0384466552734375e+02,
                      le:2.6764705777168274e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.9746154785156250e+02,
                      le:4.3000000715255737e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:10., le:5.6699025630950928e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:5., le:-7.1702867746353149e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3.1799999237060547e+01,
                      le:-5.0303316116333008e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:12., le:4.2524509131908417e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.4000000953674316e+00,
                      le:5.5747650563716888e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.2075021362304688e+02,
                      le:9.0625000000000000e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.7732054138183594e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.1020097351074219e+02,
                      le:2.2683823108673096e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:7.0900001525878906e+01,
                      le:4.8954248428344727e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.0406929016113281e+01,
                      le:1.7700162529945374e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.6166667938232422e+01,
                      le:2.8231209516525269e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:48., le:3.0425214767456055e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2682138061523438e+02,
                      le:1.0200697183609009e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.9114379882812500e+01,
                      le:2.3727333545684814e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.2433498382568359e+01,
                      le:2.8000000119209290e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:17., le:2.7999997138977051e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.0729808044433594e+02,
                      le:3.7079623341560364e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2250000000000000e+01,
                      le:2.0796568691730499e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:9.8947364807128906e+01,
                      le:1.4681372046470642e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:9.3886230468750000e+01,
                      le:1.3635620474815369e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.8953060150146484e+01,
                      le:4.0601485967636108e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:49., le:5.0499999523162842e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.4461538314819336e+01,
                      le:3.9279999732971191e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:13., le:1.8259804695844650e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.9729923248291016e+01,
                      le:1.8120914697647095e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.6943355560302734e+01,
                      le:6.2206409871578217e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:27., le:8.3500003814697266e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.0266666412353516e+01,
                      le:2.2999998927116394e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.3200756072998047e+01,
                      le:3.9066860079765320e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.3333330154418945e+00,
                      le:3.5115909576416016e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:4.6046512603759766e+01,
                      le:3.0500000715255737e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.7940980468750000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.1029802246093750e+03,
                      le:3.2815483212471008e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0254272460937500e+03,
                      le:3.5684502124786377e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9.8736175537109375e+02,
                      le:3.3129376173019409e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:9.0601922607421875e+02,
                      le:1.7948400974273682e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:104., le:4.4361448287963867e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.7023254394531250e+01,
                      le:1.9703008234500885e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.4095237731933594e+01,
                      le:4.1503649950027466e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.9399999618530273e+01,
                      le:8.3971604704856873e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.5367347717285156e+01,
                      le:4.4673961400985718e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:4.4384616851806641e+01,
                      le:2.1352307796478271e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0600000381469727e+01,
                      le:3.6296808719635010e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.6666667461395264e+00,
                      le:3.7898853421211243e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9.5538833618164062e+01,
                      le:7.6039217412471771e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:3.1857143402099609e+01,
                      le:6.5625000000000000e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:21., le:1.4500001072883606e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.7222221374511719e+01,
                      le:4.3691539764404297e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9., le:3.9484566450119019e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.7117253906250000e+04,
                      le:1.0728892683982849e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.8487026977539062e+02,
                      le:2.9842083454132080e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.7482519531250000e+02,
                      le:4.0359330177307129e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.5622167968750000e+02,
                      le:2.5110292434692383e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.2122200012207031e+02,
                      le:2.9520422220230103e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2743289947509766e+02,
                      le:8.9827984571456909e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0843478393554688e+02,
                      le:1.5416666865348816e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.4586959838867188e+01,
                      le:4.0965795516967773e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:60., le:3.8961476087570190e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0666666984558105e+01,
                      le:8.5294120013713837e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5658332824707031e+02,
                      le:1.4276960492134094e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5706250000000000e+02,
                      le:3.6289572715759277e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:32., le:2.5151145458221436e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.9290399169921875e+02,
                      le:1.2806373834609985e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.5222966003417969e+02,
                      le:1.7035457491874695e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.1333332061767578e+01,
                      le:3.5558086633682251e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.6500000000000000e+01,
                      le:4.0690287947654724e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4009880065917969e+02,
                      le:6.6121436655521393e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.3754386901855469e+01,
                      le:4.0055066347122192e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2515621948242188e+02,
                      le:5.5269606411457062e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.9565574645996094e+01,
                      le:1.6299019753932953e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.3333333015441895e+01,
                      le:3.6463895440101624e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6., le:4.0361899137496948e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.6224136352539062e+01,
                      le:3.5125908255577087e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:8.5987876892089844e+01,
                      le:-2.5276687741279602e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.6744833984375000e+04,
                      le:3.1488427519798279e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.3644580078125000e+02,
                      le:5.3063727915287018e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.8090911865234375e+01,
                      le:4.3331933021545410e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.9032257080078125e+01,
                      le:2.8431372717022896e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.9071428298950195e+01,
                      le:4.8814728856086731e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9721966552734375e+02,
                      le:2.0698398351669312e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.8082437133789062e+02,
                      le:-2.3449296951293945e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:9., le:-2.4816441535949707e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.7717391967773438e+02,
                      le:3.9515519142150879e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.2533332824707031e+01,
                      le:4.4511663913726807e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:15., le:5.1052653789520264e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.6575058593750000e+04,
                      le:2.5000000000000000e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.6890390014648438e+02,
                      le:4.5131343603134155e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.7464892578125000e+02,
                      le:2.7328431606292725e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.3090909957885742e+01,
                      le:1.8783632665872574e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.6683743286132812e+02,
                      le:3.4706214070320129e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6256985351562500e+04,
                      le:3.7533757090568542e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.8242242431640625e+02,
                      le:4.5588236302137375e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.3413383483886719e+01,
                      le:1.4901959896087646e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:7.5256243896484375e+02,
                      le:1.0455718636512756e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5539988281250000e+04,
                      le:8.3741828799247742e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.9155433654785156e+01,
                      le:5.8571562767028809e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5481519531250000e+04,
                      le:1.0049019940197468e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.5214796875000000e+04,
                      le:1.7757353186607361e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5798656250000000e+04,
                      le:3.7565052509307861e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.5491089843750000e+04,
                      le:4.1687679290771484e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5619746093750000e+04,
                      le:2.4522058665752411e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.5552910156250000e+04,
                      le:3.9206564426422119e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.3854158203125000e+04,
                      le:4.5774835348129272e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.4425360107421875e+02,
                      le:3.4545129537582397e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5447058105468750e+02,
                      le:3.6511126160621643e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:64., le:4.0028595924377441e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.1579461669921875e+02,
                      le:3.8397246599197388e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.7125000000000000e+01,
                      le:1.6242665052413940e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.0350000000000000e+02,
                      le:1.4950980246067047e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3476807617187500e+04,
                      le:2.0968137681484222e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3466676757812500e+04,
                      le:3.6453676223754883e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3371210937500000e+04,
                      le:5.9191174805164337e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:107., le:3.8242363929748535e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7285715103149414e+01,
                      le:5.1857348531484604e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7., le:3.0052846670150757e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.1835013671875000e+04,
                      le:3.8035219907760620e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1833750000000000e+04,
                      le:1.2426470220088959e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.1717333984375000e+04,
                      le:3.7262874841690063e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.1714089843750000e+04,
                      le:2.9178923368453979e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:6., le:7.1875000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.1957207489013672e+02,
                      le:3.6026102304458618e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:20., le:1.7488332986831665e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.0901818084716797e+02,
                      le:4.0827482938766479e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:8.2236114501953125e+01,
                      le:-2.5322711467742920e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6117647171020508e+01,
                      le:6.4705878496170044e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.5666666984558105e+01,
                      le:7.5321664810180664e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.0790171051025391e+02,
                      le:4.0773220360279083e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.8558135986328125e+01,
                      le:2.8313767910003662e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.7666667938232422e+01,
                      le:8.1862747669219971e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7., le:5.4656863212585449e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.1224746704101562e+01,
                      le:3.8440078496932983e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.9169883728027344e+01,
                      le:2.8744369745254517e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:14., le:4.8213398456573486e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.2105262756347656e+01,
                      le:2.8838866949081421e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.6666666030883789e+01,
                      le:2.9105392098426819e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.9105262756347656e+01,
                      le:5.8930270373821259e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.7500000000000000e+01,
                      le:2.8120750188827515e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.6630975341796875e+02,
                      le:3.1432986259460449e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1811304473876953e+02,
                      le:3.5403329133987427e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.0252298736572266e+02,
                      le:3.4926468133926392e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.5125000000000000e+01,
                      le:1.8575166165828705e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:16., le:2.4499998986721039e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.9671794891357422e+01,
                      le:2.1999999880790710e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:15., le:7.3774509131908417e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:13., le:8.4375000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.9497189331054688e+02,
                      le:3.7496501207351685e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.6948184204101562e+02,
                      le:4.9229520559310913e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.7584454345703125e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.6391304016113281e+01,
                      le:9.3858972191810608e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.1100000381469727e+01,
                      le:1.3186274468898773e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:19., le:2.1346874535083771e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.5434181213378906e+02,
                      le:3.9729186892509460e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.3407142639160156e+02,
                      le:3.1463137269020081e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:28., le:4.4082675129175186e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:24., le:3.0334639549255371e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.1002346801757812e+02,
                      le:3.7647059559822083e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.6748718261718750e+02,
                      le:3.9481630921363831e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.1672927856445312e+01,
                      le:3.0085784196853638e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.4599998474121094e+01,
                      le:3.8229054212570190e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:5., le:-1.4893563091754913e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.8799999237060547e+01,
                      le:3.8673606514930725e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.1813619613647461e+01,
                      le:1.9372335076332092e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1174613952636719e+02,
                      le:4.5710787177085876e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:11., le:1.3465312719345093e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.0422222137451172e+02,
                      le:3.9821255207061768e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9., le:3.9790636301040649e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.1996020507812500e+02,
                      le:2.8730899095535278e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.9285745239257812e+02,
                      le:3.4198522567749023e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.7199996948242188e+01,
                      le:3.1752219796180725e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.6666669845581055e+00,
                      le:9.3382358551025391e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3396340942382812e+02,
                      le:3.0588236451148987e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3825480651855469e+02,
                      le:2.8372871875762939e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.3400367736816406e+02,
                      le:4.6662253141403198e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.2453333282470703e+02,
                      le:2.9392483830451965e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3666666984558105e+01,
                      le:3.1250000000000000e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.5333333015441895e+01,
                      le:2.3650649189949036e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6., le:1.3059520721435547e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.2846154212951660e+01,
                      le:3.3192157745361328e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:13., le:4.9875691533088684e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0285714149475098e+01,
                      le:1.2898308038711548e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:7., le:8.9544181823730469e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.5800216674804688e+02,
                      le:3.4485939145088196e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.4758621215820312e+01,
                      le:4.0453431010246277e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.0272727966308594e+01,
                      le:3.2904226332902908e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.0117647171020508e+01,
                      le:3.1547927856445312e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:17., le:3.2552343606948853e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.3691775512695312e+02,
                      le:2.8885638713836670e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.8814285278320312e+01,
                      le:2.9555100202560425e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:21., le:6.3528031110763550e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:19., le:4.7776132822036743e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.2652395629882812e+02,
                      le:7.1875000000000000e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.4053869628906250e+02,
                      le:1.3884803652763367e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.9924999237060547e+01,
                      le:3.6682665348052979e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:16., le:3.7069505453109741e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8.2500000000000000e+00,
                      le:2.0821079611778259e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8., le:3.1356376409530640e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.3105355834960938e+02,
                      le:1.7926955223083496e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.3225000000000000e+02,
                      le:2.5999999046325684e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8., le:3.6673662066459656e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.7328321456909180e+01,
                      le:1.1617647111415863e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.7500000000000000e+01,
                      le:3.3859968185424805e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.9117647171020508e+01,
                      le:2.2499999403953552e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5666666984558105e+01,
                      le:3.8981050252914429e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.5858187500000000e+04,
                      le:2.8611111640930176e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.8025527343750000e+04,
                      le:1.7524510622024536e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.4276789062500000e+04,
                      le:3.8937091827392578e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.1224701171875000e+04,
                      le:3.6017721891403198e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.8110341796875000e+04,
                      le:7.5000000000000000e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.8093220703125000e+04,
                      le:6.9999998807907104e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.8073552734375000e+04,
                      le:4.8279413580894470e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.8056933593750000e+04,
                      le:4.3940687179565430e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.8051234375000000e+04,
                      le:1.2322119437158108e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.6972210937500000e+04,
                      le:1.0416666977107525e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0823996582031250e+03,
                      le:3.5670870542526245e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9., le:9.7998365759849548e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:28., le:1.6921517252922058e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:71., le:3.2914006710052490e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:23., le:5.5147060193121433e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.7546960449218750e+03,
                      le:3.0575168132781982e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.1855002441406250e+03,
                      le:1.0529220104217529e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.1603410644531250e+03,
                      le:1.1887255124747753e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.1519760742187500e+03,
                      le:1.2341994047164917e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.9638970947265625e+02,
                      le:3.7619042396545410e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.0372726440429688e+02,
                      le:4.1827982664108276e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.0973211669921875e+02,
                      le:3.8336563110351562e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.5879120826721191e+01,
                      le:-9.9351461976766586e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2153845787048340e+01,
                      le:3.8777288794517517e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:13., le:8.9859226718544960e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.0333333015441895e+01,
                      le:3.9252555370330811e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:6., le:1.2863750457763672e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.2227272033691406e+01,
                      le:3.7731623649597168e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.0915113449096680e+01,
                      le:3.8611263036727905e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:23., le:1.5198040008544922e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:21., le:1.3210783898830414e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:8.1924829101562500e+02,
                      le:1.0899019986391068e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5019841003417969e+02,
                      le:3.8080990314483643e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.4803213500976562e+02,
                      le:5.6000000238418579e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.4614285278320312e+02,
                      le:1.6544118523597717e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7., le:1.7524510622024536e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:16., le:-4.1617518663406372e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:7.5457812500000000e+02,
                      le:4.0999999642372131e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.7020033264160156e+02,
                      le:7.9370915889739990e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:126., le:3.8713586330413818e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:7.9612899780273438e+01,
                      le:1.9499999284744263e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.0230770111083984e+01,
                      le:9.3137258663773537e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.2763635253906250e+02,
                      le:6.7016172409057617e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:11., le:5.0000000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.2246606445312500e+03,
                      le:4.1282814741134644e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.5250415039062500e+03,
                      le:1.2433695793151855e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.6196630859375000e+03,
                      le:1.1936764419078827e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3.4820001220703125e+02,
                      le:3.3262357115745544e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:10., le:9.6078425645828247e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.5631342773437500e+03,
                      le:1.1568627506494522e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.5342857360839844e+02,
                      le:6.2751797959208488e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:42., le:4.0613728761672974e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.4105759277343750e+03,
                      le:5.2798128128051758e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2301667022705078e+02,
                      le:9.5588238909840584e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:120., le:3.3039617538452148e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.6718127441406250e+02,
                      le:3.9090728759765625e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3718310546875000e+02,
                      le:1.4280000329017639e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3701470947265625e+02,
                      le:1.0049019940197468e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.3410000610351562e+02,
                      le:2.0540453493595123e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:20., le:1.7016176879405975e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6., le:3.8773208856582642e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.6975653076171875e+02,
                      le:2.4042501449584961e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.4225273132324219e+01,
                      le:4.1875314712524414e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:47., le:6.9379671476781368e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:18., le:3.7500000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.9150943756103516e+01,
                      le:7.3039218783378601e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.0599998474121094e+01,
                      le:7.8666480258107185e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.4878435058593750e+03,
                      le:7.0744596421718597e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.9435104980468750e+03,
                      le:9.2647060751914978e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.8724663085937500e+03,
                      le:9.9264709278941154e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.8101362304687500e+03,
                      le:3.9491486549377441e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:2.8014006347656250e+03,
                      le:1.2500000000000000e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:5., le:5.6499999761581421e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7985000000000000e+03,
                      le:3.8652360439300537e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:15., le:-9.3332976102828979e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.5197799682617188e+01,
                      le:4.0723931789398193e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:8.7689392089843750e+01,
                      le:1.8471240997314453e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:8.6666664123535156e+01,
                      le:1.2235937118530273e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3238095092773438e+02,
                      le:4.1437107324600220e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.9641029357910156e+01,
                      le:3.6435210704803467e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.4278572082519531e+01,
                      le:5.0122551620006561e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:70., le:6.8647846579551697e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:8., le:4.1444236040115356e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:84., le:3.6881804466247559e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6.4894744873046875e+02,
                      le:-5.5572414398193359e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.7731182098388672e+01,
                      le:1.7683225870132446e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:31., le:6.5641565322875977e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:12., le:4.0901413559913635e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6.4286920166015625e+02,
                      le:8.4292478859424591e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.3514282226562500e+02,
                      le:4.0238848328590393e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.6377052307128906e+01,
                      le:1.3040312528610229e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.9042552947998047e+01,
                      le:7.9248368740081787e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.5333331298828125e+02,
                      le:-4.2592185735702515e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6., le:4.1741442680358887e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.8888414062500000e+04,
                      le:7.7984593808650970e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.6803697509765625e+03,
                      le:2.2999998927116394e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2429001464843750e+03,
                      le:4.2867648601531982e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.2348649902343750e+03,
                      le:1.4473540782928467e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:4.8454043579101562e+02,
                      le:1.2500000000000000e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.7353347778320312e+02,
                      le:3.0117747187614441e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.8730767822265625e+02,
                      le:3.0306375026702881e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:26., le:3.1323528289794922e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.0151559448242188e+02,
                      le:3.0419492721557617e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8678572082519531e+02,
                      le:6.1332501471042633e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.5573122024536133e+01,
                      le:3.4448844194412231e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:33., le:4.4025164842605591e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:7.6542633056640625e+02,
                      le:9.9209995269775391e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:7.6223150634765625e+02,
                      le:-2.0943994522094727e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.0258203125000000e+02,
                      le:4.7167974710464478e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.9814981079101562e+02,
                      le:3.5157054662704468e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:9., le:3.5794863104820251e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6., le:2.9870128631591797e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:17., le:3.0870676040649414e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.2322430419921875e+02,
                      le:3.5616290569305420e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.9662371826171875e+02,
                      le:5.0999999046325684e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.7187667846679688e+02,
                      le:3.8031931966543198e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:331., le:4.3541666865348816e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.5280807495117188e+01,
                      le:4.5425526797771454e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.9195121765136719e+01,
                      le:4.1036939620971680e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.9049999237060547e+01,
                      le:2.8089356422424316e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.0685184478759766e+01,
                      le:1.2033136188983917e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.8159999847412109e+01,
                      le:6.9899506866931915e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.0442857742309570e+01,
                      le:1.9960905611515045e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.9047954559326172e+01,
                      le:3.4565657377243042e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.9727272033691406e+01,
                      le:7.3000001907348633e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:33., le:1.9786875247955322e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:12., le:4.0614336729049683e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.7316667556762695e+01,
                      le:1.4240196347236633e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:30., le:3.7708732485771179e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6.3333334922790527e+00,
                      le:2.2603359818458557e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6., le:2.7749019861221313e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.7188336181640625e+02,
                      le:8.6191520094871521e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:9.1124031066894531e+01,
                      le:-5.4283952713012695e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.7473682403564453e+01,
                      le:3.5354644060134888e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.3660606384277344e+01,
                      le:4.0979284048080444e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.1500000000000000e+01,
                      le:1.1850653588771820e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5., le:3.4604352712631226e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8.3333330154418945e+00,
                      le:3.5652887821197510e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6., le:3.3564215898513794e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.7411926269531250e+01,
                      le:8.1454247236251831e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:19., le:3.5160565376281738e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.0927734375000000e+01,
                      le:3.6602830886840820e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.4333333969116211e+01,
                      le:1.3308823108673096e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:7.1493240356445312e+01,
                      le:2.5475051403045654e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.0795101928710938e+02,
                      le:3.8241857290267944e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.3852201843261719e+02,
                      le:2.1475377678871155e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.4461654663085938e+02,
                      le:3.8290895521640778e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.6666665077209473e+00,
                      le:2.4740805849432945e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.4645442199707031e+02,
                      le:3.1583541631698608e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.3666664123535156e+01,
                      le:2.1960783004760742e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:7.8162322998046875e+01,
                      le:2.5000000000000000e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2085714340209961e+01,
                      le:9.3627452850341797e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.2708106994628906e+01,
                      le:6.7647054791450500e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.4375000000000000e+01,
                      le:9.6875000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.0181818008422852e+01,
                      le:1.2921878695487976e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.7991220703125000e+04,
                      le:9.7331702709197998e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.8654751586914062e+02,
                      le:3.0000001192092896e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.8832559204101562e+02,
                      le:3.4506908059120178e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.4590911865234375e+01,
                      le:4.6501079201698303e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:5.0704093933105469e+01,
                      le:4.6875000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3977272987365723e+01,
                      le:1.8504902720451355e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:11., le:7.9003266990184784e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7., le:3.5050746798515320e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:4.3045455932617188e+01,
                      le:2.4176111221313477e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:44., le:1.8982842564582825e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.0399999618530273e+01,
                      le:3.8848042488098145e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5., le:3.1985294073820114e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:34., le:3.9438766241073608e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8693833984375000e+04,
                      le:3.0995613336563110e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.9487194824218750e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6.8236907958984375e+02,
                      le:3.4627437591552734e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6.5410205078125000e+02,
                      le:3.0809235572814941e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.3980000305175781e+02,
                      le:1.6160315275192261e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.1727272987365723e+01,
                      le:5.6250000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.1473682403564453e+01,
                      le:4.6454682946205139e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:3.3200000762939453e+01,
                      le:1.7386785745620728e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.1833333015441895e+01,
                      le:3.5846310853958130e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.7594393920898438e+02,
                      le:3.7613606452941895e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.3467585754394531e+02,
                      le:4.4126403331756592e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.3572694396972656e+02,
                      le:2.2368954122066498e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.3705755615234375e+02,
                      le:2.9275870323181152e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.0153846740722656e+01,
                      le:1.2450979650020599e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:50., le:3.0968135595321655e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.8257462890625000e+04,
                      le:3.7056171894073486e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.9122094726562500e+02,
                      le:4.0547335147857666e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.8286520385742188e+02,
                      le:3.8757455348968506e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.6857139587402344e+01,
                      le:8.5394971072673798e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.9105262756347656e+01,
                      le:1.7748266458511353e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.5800003051757812e+01,
                      le:1.2323693931102753e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.3279881286621094e+02,
                      le:3.1999999284744263e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:5.0350875854492188e+01,
                      le:4.3504901230335236e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.3689210510253906e+02,
                      le:2.4722221493721008e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.9534027099609375e+02,
                      le:2.8999999165534973e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.9210525512695312e+01,
                      le:3.8873121142387390e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:38., le:1.6944444179534912e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:7.5000000000000000e+00,
                      le:1.6297058761119843e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.8125659179687500e+02,
                      le:3.6555314064025879e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.5559210205078125e+02,
                      le:1.1270587891340256e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.6425533294677734e+01,
                      le:2.1726307272911072e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.7700630859375000e+04,
                      le:-2.5249226093292236e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.0123077392578125e+01,
                      le:1.3909295201301575e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:65., le:9.7426357269287109e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7674937500000000e+04,
                      le:8.2802288234233856e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.4425958251953125e+02,
                      le:-8.0620527267456055e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.4482337951660156e+01,
                      le:2.6999998092651367e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.9338943481445312e+02,
                      le:2.5000000000000000e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.7295945312500000e+04,
                      le:6.7016255855560303e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.7386886718750000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.4888889312744141e+01,
                      le:-1.8495768308639526e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5793718750000000e+04,
                      le:3.7124398350715637e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5791789062500000e+04,
                      le:1.9669118523597717e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5677917968750000e+04,
                      le:2.9502862691879272e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5621585937500000e+04,
                      le:3.8252174854278564e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.5591285156250000e+04,
                      le:4.1855978965759277e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.5593195312500000e+04,
                      le:2.3223039507865906e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.5561613281250000e+04,
                      le:3.8335090875625610e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.3683838867187500e+04,
                      le:4.1486111283302307e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7997326660156250e+02,
                      le:3.8831201195716858e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3583601562500000e+04,
                      le:3.6606520414352417e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.2101927734375000e+04,
                      le:4.1454899311065674e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2057158203125000e+04,
                      le:3.6942493915557861e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.1142856597900391e+01,
                      le:3.5229963064193726e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.6990131378173828e+01,
                      le:4.3533498048782349e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.1100000381469727e+01,
                      le:2.2499999403953552e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6500000000000000e+01,
                      le:3.1655716896057129e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:38., le:9.4897910952568054e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.3142857551574707e+01,
                      le:-2.3671701550483704e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7., le:4.5939397811889648e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.6246215820312500e+01,
                      le:3.1495097279548645e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.4333333015441895e+01,
                      le:7.2500002384185791e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6., le:6.8999999761581421e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:63., le:9.4118750095367432e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:8., le:3.5935458540916443e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.5030303955078125e+01,
                      le:2.1999999880790710e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:6.4500000000000000e+01,
                      le:4.1381534934043884e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.9619525146484375e+02,
                      le:2.8547856211662292e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.0714898681640625e+02,
                      le:4.4171243906021118e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.4368949890136719e+01,
                      le:3.3800819516181946e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3250000000000000e+01,
                      le:3.2696080207824707e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8., le:2.7941176667809486e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5.8410434722900391e+01,
                      le:4.1502615809440613e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.8041667938232422e+01,
                      le:4.4726306200027466e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:4.6200000762939453e+01,
                      le:7.0232272148132324e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:10., le:3.4056371450424194e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:19., le:2.8058826923370361e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9., le:2.7512255311012268e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.9164001464843750e+01,
                      le:2.8205814957618713e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:58., le:3.5598093271255493e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.8062500000000000e+01,
                      le:4.4697713851928711e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.3785715103149414e+01,
                      le:1.1999999731779099e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4319999694824219e+01,
                      le:3.3284425735473633e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:25., le:3.0684617161750793e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.8452011108398438e+02,
                      le:3.4447044134140015e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:5.2264705657958984e+01,
                      le:4.1340523958206177e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.4399999618530273e+01,
                      le:3.7347221374511719e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:20., le:3.7066993117332458e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:36., le:-2.4201937019824982e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.7112454223632812e+02,
                      le:5.7207755744457245e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.8553015136718750e+02,
                      le:8.7500000000000000e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.7797195434570312e+02,
                      le:2.6999998092651367e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.7537680053710938e+02,
                      le:5.0029072910547256e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9799999237060547e+01,
                      le:4.7034610062837601e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.6269775390625000e+02,
                      le:8.6397059261798859e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:12., le:3.0271892547607422e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:20., le:2.9791665077209473e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.3849139404296875e+02,
                      le:5.1121121644973755e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.1362481689453125e+02,
                      le:1.3602942228317261e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.3391387939453125e+02,
                      le:3.7933439016342163e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.0369800567626953e+02,
                      le:5.9375000000000000e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:27., le:2.7020585536956787e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:8.7555557250976562e+01,
                      le:-2.0887598395347595e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.3012987136840820e+01,
                      le:3.0996733903884888e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7., le:2.7728044986724854e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:9.1999998092651367e+00,
                      le:3.4678867459297180e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:9., le:3.7629866600036621e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.1581817626953125e+01,
                      le:1.3906277716159821e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.8285713195800781e+01,
                      le:1.2102084159851074e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.0666666984558105e+01,
                      le:3.3455884456634521e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.3666667938232422e+01,
                      le:4.0474086999893188e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.6713381958007812e+02,
                      le:2.8982242941856384e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.8741567993164062e+02,
                      le:1.5999999642372131e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0105262756347656e+01,
                      le:6.8353690207004547e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.7666666030883789e+01,
                      le:9.1976188123226166e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.8161329650878906e+02,
                      le:1.9518408179283142e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.7380847167968750e+02,
                      le:1.7341044545173645e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.2479114532470703e+01,
                      le:3.7741011381149292e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3140737915039062e+02,
                      le:7.4142158031463623e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5882352828979492e+01,
                      le:3.4688526391983032e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:17., le:3.9687305688858032e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.0864616394042969e+02,
                      le:3.1405460834503174e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:11., le:1.7220266163349152e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:203., le:4.6778795123100281e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.0178787231445312e+02,
                      le:1.6666665673255920e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.0941177368164062e+01,
                      le:9.0686276555061340e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:3.3188888549804688e+01,
                      le:6.6260337829589844e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.9858064651489258e+01,
                      le:3.5988080501556396e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.8600000381469727e+01,
                      le:3.5940688848495483e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:5., le:2.2999998927116394e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5., le:1.5414407849311829e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:15., le:2.7715855836868286e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8229069519042969e+02,
                      le:2.8151845932006836e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.6476454162597656e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:11., le:6.5999016165733337e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.5901249694824219e+02,
                      le:2.2039869427680969e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.5818182373046875e+02,
                      le:9.6496868133544922e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:11., le:2.9640465974807739e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6.1903224945068359e+01,
                      le:3.1460326910018921e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4059829711914062e+01,
                      le:3.1924515962600708e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:13., le:3.3215269446372986e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.6666666030883789e+01,
                      le:-7.9332530498504639e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:6.0020558593750000e+04,
                      le:3.6983391642570496e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.3858320312500000e+04,
                      le:1.1781045794487000e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.9915053710937500e+03,
                      le:9.6813729032874107e-03 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.3425302734375000e+03,
                      le:9.2687904834747314e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.2975000000000000e+03,
                      le:9.2483654618263245e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:6.2945102539062500e+03,
                      le:8.4475494921207428e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.0418020019531250e+03,
                      le:3.7345874309539795e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.0100682373046875e+03,
                      le:6.6199060529470444e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.5878262329101562e+02,
                      le:6.6380370408296585e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:23., le:5.0689291208982468e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:5.2782608032226562e+01,
                      le:-5.2804686129093170e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:23., le:-4.0291704237461090e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6., le:-1.0131531953811646e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6.5199996948242188e+01,
                      le:-2.1138732135295868e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.1133335113525391e+01,
                      le:4.3592295050621033e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:60., le:1.8848124742507935e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.1473516845703125e+02,
                      le:3.4180301427841187e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.3996429443359375e+02,
                      le:1.9448529183864594e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.5261535644531250e+02,
                      le:3.7238657474517822e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3.5400001525878906e+01,
                      le:-3.4854000806808472e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:20., le:3.4999999403953552e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6., le:4.6925073862075806e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.5336827087402344e+02,
                      le:3.2499998807907104e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.4028279113769531e+02,
                      le:2.8000000119209290e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.2209523773193359e+02,
                      le:1.1732842773199081e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:21., le:-2.2787966728210449e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.3083333969116211e+01,
                      le:1.0551632940769196e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2500000000000000e+01,
                      le:4.2433899641036987e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6., le:-1.1327258348464966e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5679695129394531e+02,
                      le:3.6473131179809570e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.2531250000000000e+01,
                      le:9.1999995708465576e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.3908210754394531e+01,
                      le:4.0418392419815063e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.4044445037841797e+01,
                      le:5.1678024232387543e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.3333332061767578e+01,
                      le:5.2192085422575474e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:18., le:3.4824376106262207e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.1865384674072266e+02,
                      le:1.0370968282222748e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9., le:2.7987420558929443e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.5000000000000000e+00,
                      le:1.0817453265190125e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.1501739501953125e+02,
                      le:7.6307192444801331e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.1350000000000000e+02,
                      le:3.4999999403953552e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.7279613281250000e+04,
                      le:3.6866396665573120e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.7348457031250000e+04,
                      le:2.8329247236251831e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5119084472656250e+03,
                      le:3.4422755241394043e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.1303826904296875e+02,
                      le:2.6102942228317261e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:7.0113085937500000e+02,
                      le:3.7824384868144989e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6.7556939697265625e+02,
                      le:4.0311172604560852e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.7775701904296875e+02,
                      le:5.6378785520792007e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:8.9888885498046875e+01,
                      le:3.3255779743194580e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:44., le:3.9503630995750427e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.1695594787597656e+01,
                      le:3.0012255907058716e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:56., le:2.2438725829124451e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8., le:2.8089708089828491e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.6799999237060547e+01,
                      le:4.8406861722469330e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:10., le:2.7691993117332458e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.2090751953125000e+03,
                      le:3.8719925284385681e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.2471636962890625e+02,
                      le:3.5439729690551758e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.0031867980957031e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.6647056579589844e+01,
                      le:1.1715686321258545e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.7173782348632812e+01,
                      le:3.4239476919174194e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5733333587646484e+01,
                      le:2.1225491166114807e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.6084747314453125e+01,
                      le:2.6523527503013611e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7428571701049805e+01,
                      le:3.1618863344192505e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:8.3999996185302734e+00,
                      le:2.1283006668090820e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.4468963623046875e+01,
                      le:3.1446081399917603e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.3280000686645508e+01,
                      le:2.1500000357627869e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:29., le:4.6936273574829102e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4443984375000000e+03,
                      le:8.5784316062927246e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.3237937011718750e+03,
                      le:4.2076501250267029e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.2976379394531250e+03,
                      le:2.9044117778539658e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:3.2314831542968750e+03,
                      le:3.1999999284744263e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:8.2230522155761719e+01,
                      le:7.7999997138977051e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.1333332061767578e+01,
                      le:4.1000002622604370e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6., le:4.8000001907348633e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.2303698730468750e+02,
                      le:5.3625572472810745e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.0443439483642578e+01,
                      le:3.6035305261611938e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:33., le:4.7015711665153503e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:13., le:2.2755882143974304e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.0269723510742188e+02,
                      le:2.6156044006347656e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.9976797485351562e+02,
                      le:3.6261332035064697e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.6250000000000000e+01,
                      le:3.2157844305038452e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5186402343750000e+04,
                      le:2.3756650090217590e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5014703125000000e+04,
                      le:1.7251130938529968e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.4968015625000000e+04,
                      le:4.1757285594940186e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4961777343750000e+04,
                      le:5.4044120013713837e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.4664156250000000e+04,
                      le:3.8268694281578064e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.3303159179687500e+04,
                      le:9.0625000000000000e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.1468308593750000e+04,
                      le:4.5220591127872467e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0947241210937500e+02,
                      le:3.8153252005577087e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.7105796813964844e+02,
                      le:9.3750000000000000e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:1.9526866149902344e+02,
                      le:2.4945330619812012e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.4823530197143555e+01,
                      le:5.1030576229095459e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.5666666984558105e+01,
                      le:1.8266563415527344e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.0961337280273438e+02,
                      le:3.5608112812042236e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.7138610839843750e+01,
                      le:-8.3180679939687252e-04 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:9.6354385375976562e+01,
                      le:5.3125000000000000e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9.3250000000000000e+01,
                      le:2.4497549235820770e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6., le:3.4591597318649292e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.4015151977539062e+01,
                      le:1.4877450466156006e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:12., le:1.8642307817935944e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.6047618865966797e+01,
                      le:2.5000000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:21., le:3.1219220161437988e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:12., le:4.0558624267578125e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.9939471435546875e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.9644909667968750e+02,
                      le:4.4321894645690918e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.5919999694824219e+02,
                      le:5.3441178798675537e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.5411320495605469e+02,
                      le:3.8316994905471802e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.5434640502929688e+02,
                      le:7.9656861722469330e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.4417361450195312e+02,
                      le:2.8288921713829041e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.9153846740722656e+01,
                      le:1.3272058963775635e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:52., le:4.0126633644104004e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.1732102966308594e+02,
                      le:2.7912363409996033e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4500000000000000e+01,
                      le:3.4366828203201294e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.1364324951171875e+02,
                      le:1.5036764740943909e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5., le:3.4957897663116455e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.1089181518554688e+02,
                      le:3.4892570972442627e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.5679644775390625e+02,
                      le:4.0584990382194519e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.2291619873046875e+02,
                      le:3.5103952884674072e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.1562965393066406e+01,
                      le:1.7928922176361084e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.3660869598388672e+01,
                      le:2.7947676181793213e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.8222221374511719e+01,
                      le:3.4170977771282196e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9., le:3.9501637220382690e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:23., le:2.2999998927116394e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.6215446472167969e+01,
                      le:2.9205828905105591e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.5000000000000000e+00,
                      le:3.7583246827125549e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.9666667938232422e+01,
                      le:1.6876704990863800e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.4354687500000000e+02,
                      le:1.2889730930328369e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.7057980346679688e+02,
                      le:3.8801571726799011e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.1666669845581055e+00,
                      le:3.8775539398193359e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.8888893127441406e+00,
                      le:5.5180273950099945e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8., le:1.1288225650787354e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.6983987426757812e+02,
                      le:6.3050143420696259e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.9703390502929688e+02,
                      le:3.5929727554321289e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:59., le:3.5912728309631348e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:7.7199996948242188e+01,
                      le:9.2769607901573181e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:4.4350875854492188e+01,
                      le:1.9720260798931122e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.7036170959472656e+01,
                      le:4.0072053670883179e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.5099998474121094e+01,
                      le:1.6776961088180542e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.0574630737304688e+01,
                      le:2.3843953013420105e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.5382980346679688e+01,
                      le:3.5928794741630554e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.7043479919433594e+01,
                      le:8.6534969508647919e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.3666666030883789e+01,
                      le:3.9751610159873962e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.3842105865478516e+01,
                      le:9.1388836503028870e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6., le:2.6960784196853638e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.2461540222167969e+01,
                      le:3.9680850505828857e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.1399999618530273e+01,
                      le:4.0177816152572632e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.0701422119140625e+02,
                      le:3.1196895241737366e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.0411117553710938e+02,
                      le:3.4575238823890686e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.3333334922790527e+00,
                      le:9.2401966452598572e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6., le:3.8616847991943359e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.0140859985351562e+02,
                      le:3.5518938302993774e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:28., le:4.1028720140457153e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6., le:4.2524509131908417e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.8250000000000000e+02,
                      le:4.1608712077140808e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:6.4050636291503906e+01,
                      le:2.1875000000000000e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.5960815429687500e+01,
                      le:1.1629901826381683e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0600000381469727e+01,
                      le:1.1691176146268845e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.6666667461395264e+00,
                      le:2.0955882966518402e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.4746750000000000e+04,
                      le:2.4000000953674316e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.6845179687500000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.6568230468750000e+04,
                      le:3.9201566576957703e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.6514419921875000e+04,
                      le:1.3872548937797546e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.6287308593750000e+04,
                      le:4.0808826684951782e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:2.5446242187500000e+04,
                      le:3.5074999928474426e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.9530148925781250e+03,
                      le:5.0000000745058060e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:7.3043479919433594e+01,
                      le:3.5074278712272644e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:23., le:7.4130713939666748e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.8852478027343750e+03,
                      le:4.4087326526641846e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.3515236816406250e+03,
                      le:4.5423042774200439e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:2.1495007812500000e+04,
                      le:9.3750000000000000e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:266., le:-1.4452900886535645e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.4662792968750000e+02,
                      le:5.1732454448938370e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:3.2714286804199219e+01,
                      le:1.5625000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.7571428298950195e+01,
                      le:8.4558827802538872e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2153845787048340e+01,
                      le:3.4357827901840210e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.2253228759765625e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.9792449951171875e+02,
                      le:4.6553307771682739e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.1401962280273438e+02,
                      le:3.4536591172218323e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.8609195709228516e+01,
                      le:3.1003594398498535e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.5799999237060547e+01,
                      le:2.6017591357231140e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6., le:4.6664061546325684e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.8080673217773438e+02,
                      le:4.9025976657867432e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4442147827148438e+02,
                      le:4.7633713483810425e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.5952069091796875e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.5049041748046875e+02,
                      le:4.5747548341751099e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4706451416015625e+02,
                      le:2.9860922694206238e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.6822511672973633e+01,
                      le:4.0386107563972473e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:20., le:2.3174019157886505e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:8.6000003814697266e+00,
                      le:5.3140208125114441e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.6666669845581055e+00,
                      le:2.7900853753089905e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.2431747436523438e+01,
                      le:1.0796568542718887e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.2565216064453125e+01,
                      le:1.6936275362968445e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:18., le:1.9310709834098816e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:18., le:9.6160128712654114e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5., le:1.4203430712223053e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.4802490234375000e+02,
                      le:4.5002287626266479e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.2339399719238281e+02,
                      le:1.1866830289363861e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.2035014343261719e+02,
                      le:5.3599674254655838e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6., le:4.1546875238418579e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1715384674072266e+02,
                      le:1.0551470518112183e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:13., le:2.3343610763549805e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.3333334922790527e+00,
                      le:3.5784801840782166e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6., le:2.9274222254753113e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:32., le:2.6267111301422119e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.0080093383789062e+02,
                      le:6.1151959002017975e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.1667764282226562e+02,
                      le:2.1152612566947937e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.6850000000000000e+02,
                      le:3.3533394336700439e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.4058822631835938e+01,
                      le:4.0415930747985840e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:34., le:1.1299020051956177e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:5.2541412353515625e+01,
                      le:1.8712249994277954e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.0142856597900391e+01,
                      le:3.0653348565101624e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.2666666984558105e+01,
                      le:5.0000000000000000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:45., le:4.0978181362152100e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.9233538818359375e+02,
                      le:9.0625000000000000e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8936363220214844e+02,
                      le:3.3792242407798767e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.9016326904296875e+02,
                      le:9.6241831779479980e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9009230041503906e+02,
                      le:2.1029451489448547e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8918373107910156e+02,
                      le:2.9237431287765503e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.3447620391845703e+01,
                      le:7.1875000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.4622222900390625e+02,
                      le:2.1475815773010254e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5199999809265137e+01,
                      le:1.4297385513782501e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:10., le:1.3051471114158630e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.1646785156250000e+04,
                      le:1.0677287727594376e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.6377922363281250e+03,
                      le:1.0821847245097160e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:2.5111040039062500e+03,
                      le:-1.7598316771909595e-03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8029259033203125e+03,
                      le:3.9173153042793274e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.4844139099121094e+01,
                      le:7.3507209308445454e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.7079999923706055e+01,
                      le:8.1249997019767761e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:25., le:9.7267970442771912e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:25., le:4.1434738039970398e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.6396588134765625e+02,
                      le:3.3664238452911377e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.6024853515625000e+02,
                      le:4.2329543828964233e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:7.5812811279296875e+02,
                      le:1.3924062252044678e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.5506555175781250e+02,
                      le:1.1151961050927639e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:763., le:4.1786003112792969e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.2636363983154297e+01,
                      le:6.1772600747644901e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:11., le:9.0591505169868469e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.2842105865478516e+01,
                      le:4.6809586882591248e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:38., le:3.5495442152023315e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8666101074218750e+02,
                      le:3.5791188478469849e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.5429502868652344e+02,
                      le:2.6999998092651367e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.1384614944458008e+01,
                      le:3.9461272954940796e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.1181818008422852e+01,
                      le:3.3099657297134399e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.6666669845581055e+00,
                      le:5.5392161011695862e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5017198181152344e+02,
                      le:8.3946079015731812e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:19., le:8.4566995501518250e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.4007142639160156e+02,
                      le:9.6875000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.6399999618530273e+01,
                      le:2.0770686864852905e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5., le:3.9338234812021255e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.9973607421875000e+04,
                      le:1.1887255124747753e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.9366085205078125e+03,
                      le:3.6566352844238281e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:8.2937243652343750e+02,
                      le:3.4705853462219238e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.7212677001953125e+02,
                      le:7.3000001907348633e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:7.6043939208984375e+02,
                      le:1.5625000000000000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.3333332061767578e+01,
                      le:8.8235298171639442e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6., le:4.3435201048851013e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.3423529052734375e+02,
                      le:3.5988384485244751e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.2666667938232422e+01,
                      le:9.3300655484199524e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:18., le:2.0473432540893555e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.3889285278320312e+02,
                      le:-1.1070515960454941e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.2250000000000000e+01,
                      le:8.5130721330642700e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8., le:4.1778266429901123e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.3787711181640625e+03,
                      le:2.3490939140319824e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.3353226318359375e+03,
                      le:3.6814406514167786e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.1095999908447266e+02,
                      le:1.2555113434791565e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.0344154357910156e+01,
                      le:4.0253776311874390e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:17., le:3.6504298448562622e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:28., le:-9.8376087844371796e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3122438964843750e+03,
                      le:1.4828431420028210e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.2862388916015625e+03,
                      le:3.0021205544471741e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:15., le:5.1999998092651367e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.2763582763671875e+03,
                      le:1.2009804137051105e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.8328571319580078e+01,
                      le:1.5519934892654419e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:35., le:3.8316178321838379e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.6470588684082031e+01,
                      le:5.2934372425079346e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.6968542480468750e+02,
                      le:9.4362748786807060e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.7544067382812500e+02,
                      le:1.2400189042091370e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6448806762695312e+02,
                      le:9.6813729032874107e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3711111450195312e+02,
                      le:2.5363719463348389e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.0888889312744141e+01,
                      le:4.2000001668930054e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.2253845214843750e+01,
                      le:3.9270344376564026e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.3725490570068359e+01,
                      le:4.0500000119209290e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.4600000381469727e+01,
                      le:1.6906863451004028e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:13., le:7.2508171200752258e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8904875000000000e+04,
                      le:3.4276962280273438e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.8816681640625000e+04,
                      le:3.7836787104606628e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.0628276367187500e+03,
                      le:2.7655228972434998e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.0133399047851562e+03,
                      le:5.9783041477203369e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.7620645141601562e+02,
                      le:-2.2322830557823181e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.3207790374755859e+01,
                      le:1.3672897219657898e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.4883018493652344e+02,
                      le:1.3340677320957184e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.5006976318359375e+02,
                      le:4.5886918902397156e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.5062152099609375e+02,
                      le:3.9019999504089355e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.6786407470703125e+01,
                      le:3.8023114204406738e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.3746269226074219e+01,
                      le:4.0179103612899780e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.1166667938232422e+01,
                      le:2.8782680630683899e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.2250000000000000e+01,
                      le:4.9754902720451355e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.7864689453125000e+04,
                      le:3.1706148386001587e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.4959719848632812e+02,
                      le:3.9934992790222168e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.6081668090820312e+02,
                      le:3.6905485391616821e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.2662559509277344e+01,
                      le:6.2867648899555206e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.6232661437988281e+02,
                      le:1.3391562700271606e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.6108108520507812e+01,
                      le:2.6012498140335083e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.0278613281250000e+02,
                      le:2.3804374039173126e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7494166015625000e+04,
                      le:8.0718949437141418e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.6900039672851562e+02,
                      le:3.6572790145874023e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:34., le:2.6572000980377197e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.5667657470703125e+02,
                      le:-2.8702467679977417e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.7266330078125000e+04,
                      le:4.6446077525615692e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5421691894531250e+03,
                      le:2.6102941483259201e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.4734054687500000e+04,
                      le:3.8925476372241974e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.8156925964355469e+02,
                      le:7.1875000000000000e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.9111404418945312e+01,
                      le:3.8531833887100220e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.6666667938232422e+01,
                      le:5.0801795721054077e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:26., le:4.6875000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.4125543212890625e+02,
                      le:3.7443009018898010e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:16., le:4.1843807697296143e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.3248712158203125e+02,
                      le:1.0785624980926514e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.5666666984558105e+01,
                      le:1.3112744688987732e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:121., le:2.2230170667171478e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.5670609375000000e+04,
                      le:2.8500819206237793e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.8176285156250000e+04,
                      le:1.5808824449777603e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.4162433593750000e+04,
                      le:1.2406045198440552e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.1453964843750000e+04,
                      le:3.6287963390350342e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.5755619140625000e+04,
                      le:3.5981577634811401e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.5593011718750000e+04,
                      le:1.4583333395421505e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.5505326171875000e+04,
                      le:3.4650593996047974e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0401892089843750e+03,
                      le:3.4648925065994263e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0395000000000000e+03,
                      le:2.7899456024169922e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.6896553039550781e+01,
                      le:3.9302700757980347e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4471326171875000e+04,
                      le:4.1344815492630005e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4421066406250000e+04,
                      le:3.5006940364837646e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.4704737548828125e+03,
                      le:4.6778333187103271e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.4037036895751953e+01,
                      le:4.5104610919952393e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:54., le:8.7663397192955017e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:9.0176872253417969e+01,
                      le:9.5464124679565430e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:9.2187500000000000e+01,
                      le:5.2999997138977051e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9.4021278381347656e+01,
                      le:4.3583497405052185e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9.2222221374511719e+01,
                      le:1.0784313827753067e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.7633222961425781e+02,
                      le:8.8766336441040039e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:172., le:1.3970588333904743e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.2399999618530273e+01,
                      le:-2.9283609986305237e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:5., le:7.5000000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:6.7811152343750000e+03,
                      le:1.2069407850503922e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.6699682617187500e+03,
                      le:3.6779361963272095e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5.6787851562500000e+03,
                      le:2.6471570134162903e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.6619340820312500e+03,
                      le:3.8863423466682434e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:5.6561845703125000e+03,
                      le:3.3622169494628906e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.4731022949218750e+03,
                      le:5.5054768919944763e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:15., le:4.0999999642372131e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:40., le:3.9866137504577637e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.1768421173095703e+01,
                      le:4.1148877143859863e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.0941177368164062e+01,
                      le:8.8807195425033569e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.9555555343627930e+01,
                      le:5.7499998807907104e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9., le:1.6399674117565155e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:20., le:1.5620914101600647e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5487683105468750e+03,
                      le:8.1495098769664764e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:8.6693682861328125e+02,
                      le:7.5259301811456680e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.5377557373046875e+02,
                      le:1.0539215989410877e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.7894165039062500e+02,
                      le:7.9861111938953400e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.4767816162109375e+02,
                      le:7.5980395078659058e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.6308822631835938e+01,
                      le:4.2908406257629395e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9.0666664123535156e+01,
                      le:7.6511442661285400e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:12., le:8.8127449154853821e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.1745266723632812e+02,
                      le:3.7343490123748779e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.0239997863769531e+01,
                      le:8.3500003814697266e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:75., le:7.0792481303215027e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.5100793457031250e+02,
                      le:1.4415534213185310e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5015383911132812e+02,
                      le:1.3480392284691334e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.0241242675781250e+03,
                      le:3.7000000476837158e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2435148620605469e+02,
                      le:9.0851709246635437e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:8.6319587707519531e+01,
                      le:2.4040850996971130e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:8.4549453735351562e+01,
                      le:2.1875000000000000e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.6571430206298828e+01,
                      le:4.4112935662269592e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.4037734985351562e+01,
                      le:8.4558827802538872e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9.4317089843750000e+02,
                      le:8.3006531000137329e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.4149566650390625e+02,
                      le:3.0372315645217896e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.2581121826171875e+02,
                      le:2.2635361552238464e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.9518540039062500e+03,
                      le:3.8410007953643799e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:2.9101323242187500e+03,
                      le:-1.0795547068119049e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.2655988769531250e+03,
                      le:1.5073529444634914e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2570009765625000e+03,
                      le:3.6884075403213501e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:25., le:3.8532650470733643e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2402856445312500e+03,
                      le:3.8037872314453125e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7., le:3.8062912225723267e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:14., le:3.6292606592178345e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.9104650878906250e+02,
                      le:3.6832141876220703e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.8174560546875000e+02,
                      le:3.1020355224609375e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.6852453613281250e+02,
                      le:3.4839808940887451e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.3172137451171875e+02,
                      le:4.4437599182128906e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:12., le:1.8500000238418579e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.2479998779296875e+02,
                      le:3.4058186411857605e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:60., le:3.6178228259086609e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.4443807983398438e+02,
                      le:1.4991830289363861e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:26., le:3.5899865627288818e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5495555114746094e+02,
                      le:1.5936577320098877e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:20., le:1.0455603897571564e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.4033332824707031e+02,
                      le:4.5655655860900879e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:24., le:1.9473040103912354e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5948610839843750e+03,
                      le:3.7577638030052185e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.3717871093750000e+03,
                      le:3.4269195795059204e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1497560882568359e+02,
                      le:4.1395384073257446e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.8106666564941406e+01,
                      le:2.0282361656427383e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:75., le:3.3956947922706604e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.3153039550781250e+03,
                      le:2.0971870422363281e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.3191794433593750e+03,
                      le:3.3630341291427612e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:8., le:1.7986109852790833e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.3414467773437500e+03,
                      le:4.3396687507629395e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.3320053710937500e+03,
                      le:3.5910466313362122e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.6166666030883789e+01,
                      le:7.3027513921260834e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.9005431640625000e+04,
                      le:3.1758123636245728e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.1224404296875000e+03,
                      le:3.5940498113632202e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.8682668457031250e+03,
                      le:2.2999998927116394e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.6913011474609375e+03,
                      le:3.0708670616149902e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5302130126953125e+03,
                      le:3.8719379901885986e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.4815686035156250e+02,
                      le:3.8689202070236206e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.4782388305664062e+02,
                      le:3.3615356683731079e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:23., le:3.3596742153167725e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.3026864624023438e+02,
                      le:2.6977124810218811e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.6983740234375000e+02,
                      le:2.8241667151451111e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:3.5628570556640625e+01,
                      le:5.7839813232421875e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.1230262756347656e+01,
                      le:4.5912501215934753e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.4666666984558105e+01,
                      le:1.0000000149011612e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:19., le:8.4375000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.4171110534667969e+02,
                      le:2.6875001192092896e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.3047618865966797e+01,
                      le:3.4848657250404358e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:42., le:2.4033483862876892e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.2619091796875000e+02,
                      le:1.8606287240982056e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.3523094177246094e+02,
                      le:6.9507807493209839e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.9400001525878906e+01,
                      le:2.7387359738349915e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5., le:3.1498879194259644e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.0516513824462891e+02,
                      le:1.5971337258815765e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.0372000122070312e+02,
                      le:2.9840579628944397e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.1757575988769531e+01,
                      le:2.3221287131309509e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.4764131164550781e+02,
                      le:1.4981488883495331e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.4516348266601562e+02,
                      le:2.9196125268936157e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.1681818008422852e+01,
                      le:2.9534313827753067e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:11., le:5.8823530562222004e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:16., le:4.1500002145767212e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.4733784484863281e+02,
                      le:7.5000000000000000e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.3901838684082031e+02,
                      le:1.9419828057289124e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8125000000000000e+01,
                      le:3.6607581377029419e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:15., le:3.0824071168899536e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.6347448730468750e+02,
                      le:1.0960620641708374e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.6453189086914062e+02,
                      le:5.5288016796112061e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.5726559448242188e+02,
                      le:2.4772605299949646e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.5583761596679688e+02,
                      le:3.9674752950668335e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.0778318786621094e+02,
                      le:6.9607846438884735e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.0716071319580078e+02,
                      le:1.9779580831527710e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9222221374511719e+01,
                      le:4.0069472789764404e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9., le:3.8581264019012451e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.8541738281250000e+04,
                      le:3.5536074638366699e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.7774688720703125e+02,
                      le:3.4113138914108276e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:6.4853112792968750e+02,
                      le:6.3995921611785889e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:6.6307635498046875e+02,
                      le:1.2813897430896759e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.4704895019531250e+02,
                      le:3.9247382432222366e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.4955554199218750e+02,
                      le:7.3500001430511475e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9., le:1.4072713255882263e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.0538700103759766e+01,
                      le:4.0466991066932678e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:17., le:2.1363234519958496e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:19., le:3.5320312976837158e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7036666870117188e+02,
                      le:4.1390377283096313e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2189954376220703e+02,
                      le:2.5628775358200073e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.2817358398437500e+02,
                      le:1.8031045794487000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.7729164123535156e+01,
                      le:3.6642156541347504e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.5038961410522461e+01,
                      le:3.1499999761581421e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6.6156280517578125e+01,
                      le:8.5017964243888855e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.7072227478027344e+01,
                      le:1.5110293030738831e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.0931037902832031e+01,
                      le:3.3029966056346893e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.0615385055541992e+01,
                      le:1.6499999165534973e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.2501705932617188e+02,
                      le:3.4000000357627869e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.5587242126464844e+01,
                      le:3.1000000238418579e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.9400001525878906e+01,
                      le:8.8085785508155823e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5., le:3.2958167791366577e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:9.8888893127441406e+00,
                      le:3.9169998168945312e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9., le:1.4701798558235168e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:86., le:-3.7898296117782593e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6., le:4.7863259911537170e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.8131410156250000e+04,
                      le:6.2753938138484955e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.3981002807617188e+02,
                      le:1.0575979948043823e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.7855607604980469e+02,
                      le:3.8104173541069031e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.6894595336914062e+02,
                      le:8.5130721330642700e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.0591398239135742e+01,
                      le:3.2253700494766235e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.7500000000000000e+01,
                      le:4.3793845921754837e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6., le:3.4517684578895569e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:13., le:8.4803923964500427e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.5014495849609375e+01,
                      le:3.7181639671325684e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.0883155822753906e+01,
                      le:1.2058822810649872e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.1100000381469727e+01,
                      le:3.9161849021911621e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:20., le:1.9020593166351318e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8333333969116211e+01,
                      le:2.9145455360412598e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.1505119323730469e+01,
                      le:3.4706333279609680e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.9666666030883789e+01,
                      le:4.3750002980232239e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:50., le:-2.7403788566589355e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.4331169128417969e+01,
                      le:1.2426470220088959e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.4347826004028320e+01,
                      le:7.9999995231628418e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:23., le:1.2745098769664764e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.1999998092651367e+00,
                      le:7.6137587428092957e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9., le:2.2285947203636169e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.8133677734375000e+04,
                      le:-2.5694363117218018e+00 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.0684482574462891e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1101851654052734e+02,
                      le:5.2179455757141113e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0666666412353516e+02,
                      le:6.3725491054356098e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8., le:1.2050653994083405e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8231078125000000e+04,
                      le:1.1645428836345673e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.6495996093750000e+02,
                      le:6.2622547149658203e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.8369358825683594e+02,
                      le:4.0201777219772339e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.6957911682128906e+02,
                      le:4.0711802244186401e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.1595832824707031e+01,
                      le:4.1120722889900208e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.3019207763671875e+02,
                      le:4.0544673800468445e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.3049775695800781e+02,
                      le:2.4207516014575958e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.3854190063476562e+02,
                      le:5.2825761958956718e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.8011339843750000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.8592214965820312e+02,
                      le:-1.4915752410888672e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.0099617767333984e+02,
                      le:-1.4078662395477295e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.7853792968750000e+04,
                      le:3.3531576395034790e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.8947338867187500e+02,
                      le:3.6860451102256775e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.7194349609375000e+04,
                      le:6.7034319043159485e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5683250000000000e+04,
                      le:3.7117022275924683e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.5268625000000000e+04,
                      le:7.4641499519348145e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5310980468750000e+04,
                      le:2.1457986533641815e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5170269531250000e+04,
                      le:2.7450978755950928e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.5205167968750000e+04,
                      le:4.1670608520507812e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.5194085937500000e+04,
                      le:3.8562458753585815e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:1.3559768554687500e+04,
                      le:6.1185326427221298e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.3419789062500000e+04,
                      le:4.3208333849906921e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.2953592773437500e+04,
                      le:4.0874183177947998e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.7736471557617188e+02,
                      le:3.9116096496582031e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.5897808837890625e+02,
                      le:2.7520108968019485e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.6756521606445312e+02,
                      le:3.5047847777605057e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1222033691406250e+02,
                      le:3.8548755645751953e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.1817009765625000e+04,
                      le:4.1611948609352112e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.1816476562500000e+04,
                      le:6.5460443496704102e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.0138757324218750e+02,
                      le:6.5607018768787384e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.3636363983154297e+01,
                      le:3.4793990850448608e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.0100000381469727e+01,
                      le:3.0518331527709961e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:19., le:3.9215687662363052e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9.7272729873657227e+00,
                      le:6.6103428602218628e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.1999998092651367e+00,
                      le:2.8392553329467773e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:10., le:3.6947470903396606e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.4380453491210938e+02,
                      le:2.8802514076232910e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.2402635192871094e+02,
                      le:2.1000000834465027e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0994139099121094e+02,
                      le:1.1440310627222061e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:21., le:2.5114870071411133e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.5526313781738281e+01,
                      le:3.3674323558807373e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:9.5982353210449219e+01,
                      le:7.9999998211860657e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:34., le:4.2495915293693542e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:80., le:2.9571467638015747e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.5109218597412109e+01,
                      le:2.3812040686607361e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:30., le:5.0000000000000000e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:2.5435483932495117e+01,
                      le:4.3750000000000000e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2851852416992188e+01,
                      le:1.2230392545461655e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:27., le:4.3823528289794922e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:16., le:-1.4074684381484985e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.6252751159667969e+02,
                      le:2.4215422570705414e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.7489877700805664e+01,
                      le:3.1356209516525269e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:18., le:1.1654411256313324e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.6533332824707031e+01,
                      le:3.0529128387570381e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.8888893127441406e+00,
                      le:1.7961025238037109e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.3333334922790527e+00,
                      le:1.2742727994918823e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.5342999267578125e+02,
                      le:3.4505337476730347e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:7., le:3.6839866638183594e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5027485656738281e+02,
                      le:7.1078434586524963e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.5381919860839844e+02,
                      le:2.4063357710838318e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1733333587646484e+01,
                      le:3.5129395127296448e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:151., le:2.7791047096252441e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.0600387573242188e+02,
                      le:1.6176471114158630e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:4.0264880371093750e+02,
                      le:2.8000000119209290e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.7714286804199219e+01,
                      le:2.8741216659545898e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:42., le:4.0777122974395752e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:19., le:9.3750000000000000e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.7132159423828125e+02,
                      le:4.3784227222204208e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5142856597900391e+01,
                      le:5.9023778885602951e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7., le:2.8999999165534973e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:344., le:4.2638820409774780e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.6717610168457031e+02,
                      le:-2.6312484741210938e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.9666667938232422e+01,
                      le:4.4218137860298157e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:12., le:-6.9502238184213638e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5112345886230469e+02,
                      le:4.0733352303504944e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.0923076629638672e+01,
                      le:2.3556476831436157e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.9846153259277344e+01,
                      le:3.4671688079833984e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:13., le:5.0000000000000000e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.3980000305175781e+02,
                      le:3.9730978012084961e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5221052551269531e+02,
                      le:4.4444444775581360e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.4933332824707031e+02,
                      le:2.1229358017444611e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6., le:3.7717032432556152e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.9134710693359375e+02,
                      le:-2.5552127361297607e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:6.4030769348144531e+01,
                      le:4.7134968638420105e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.3666667938232422e+01,
                      le:2.2499999403953552e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.3391033935546875e+02,
                      le:2.9374220967292786e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.6949507141113281e+02,
                      le:5.0810623168945312e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.4729032897949219e+02,
                      le:2.9644608497619629e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.3983660888671875e+02,
                      le:3.7144011259078979e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.4255102539062500e+02,
                      le:-1.9226500988006592e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6., le:5.0898909568786621e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3982051086425781e+02,
                      le:1.0358595103025436e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.4060607910156250e+01,
                      le:4.0478268265724182e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.1142856597900391e+01,
                      le:3.2051360607147217e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7., le:3.0064839124679565e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.5991906738281250e+02,
                      le:3.7826797366142273e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.4866015625000000e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.5250000000000000e+01,
                      le:9.6487864851951599e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8., le:3.1934261322021484e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.3287609863281250e+02,
                      le:3.9015698432922363e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.1493026733398438e+02,
                      le:3.7496501207351685e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.7261999511718750e+02,
                      le:8.4375000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.0837303161621094e+01,
                      le:1.4647271633148193e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.0976188659667969e+01,
                      le:8.4375000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.4296297073364258e+01,
                      le:6.1047099530696869e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.8651161193847656e+01,
                      le:3.7937989830970764e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.5893884277343750e+02,
                      le:3.8056722283363342e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:7.2388236999511719e+01,
                      le:4.6875000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:5.8790725708007812e+01,
                      le:1.1560205221176147e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.0961016845703125e+02,
                      le:9.2999994754791260e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.1027586364746094e+02,
                      le:1.6788724064826965e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.1744000244140625e+02,
                      le:3.6769670248031616e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:47., le:3.9023262262344360e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8., le:4.2429649829864502e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5.9549843750000000e+04,
                      le:2.9742974042892456e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.2078785156250000e+04,
                      le:2.4000000953674316e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.8039144531250000e+04,
                      le:3.2023992389440536e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.7305091796875000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.6907728515625000e+04,
                      le:6.2254905700683594e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:2.6848031250000000e+04,
                      le:3.1250000000000000e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.9975559082031250e+03,
                      le:5.0000000745058060e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.2113043212890625e+02,
                      le:3.7935441732406616e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:23., le:2.8929656744003296e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.8790158691406250e+03,
                      le:1.0992646962404251e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.0000399780273438e+02,
                      le:1.1956410109996796e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:501., le:1.1017157137393951e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:69., le:1.0571895539760590e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.9927999877929688e+02,
                      le:1.9709866493940353e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0030303955078125e+01,
                      le:2.9411766678094864e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.0666666030883789e+01,
                      le:1.6091194748878479e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.0719146728515625e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:7.2227673339843750e+02,
                      le:7.9437911510467529e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4.8479999542236328e+01,
                      le:3.4376120567321777e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.9461538314819336e+01,
                      le:4.0728729963302612e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:13., le:4.0908730030059814e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.9354675292968750e+02,
                      le:4.3843954801559448e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.9066894531250000e+02,
                      le:4.6323530375957489e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.8181398010253906e+02,
                      le:3.2141978740692139e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:5.0400001525878906e+01,
                      le:-5.8581662178039551e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6571428298950195e+01,
                      le:4.3897658586502075e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4105262756347656e+02,
                      le:1.4456698298454285e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:38., le:1.4893791079521179e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.1204254150390625e+02,
                      le:3.0412581562995911e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:47., le:1.2154412269592285e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.1436441802978516e+02,
                      le:2.2605554759502411e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.2473682403564453e+01,
                      le:3.1665581464767456e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.7904762268066406e+01,
                      le:3.2689940929412842e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.2153845787048340e+01,
                      le:5.0000000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:13., le:1.9381865859031677e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.0363636016845703e+01,
                      le:9.0073525905609131e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:19., le:-1.3418476581573486e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8., le:6.5686278045177460e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.4532676696777344e+01,
                      le:2.7449041604995728e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.2994758605957031e+01,
                      le:7.0861771702766418e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:13., le:2.4326980113983154e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.7645126342773438e+01,
                      le:3.0794137716293335e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9., le:1.2764602899551392e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9., le:5.2090957760810852e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.1888885498046875e+01,
                      le:3.0969369411468506e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:9., le:6.7527570724487305e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:10., le:3.2201796770095825e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.4866158203125000e+04,
                      le:2.8772440552711487e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.7622658203125000e+04,
                      le:9.6813729032874107e-03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:7.9915625000000000e+03,
                      le:1.1454574763774872e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.7878417968750000e+03,
                      le:7.9020243138074875e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5.7117226562500000e+03,
                      le:1.0249346494674683e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.3378012695312500e+03,
                      le:3.8996154069900513e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.0590097656250000e+03,
                      le:3.9686691761016846e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.0161468505859375e+03,
                      le:7.5264777988195419e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:52., le:8.2165032625198364e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:4.0969671630859375e+02,
                      le:3.5506251454353333e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.0733551025390625e+02,
                      le:9.9264709278941154e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.8732888793945312e+02,
                      le:4.6999999880790710e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.6785713195800781e+01,
                      le:1.4102053642272949e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2078461456298828e+02,
                      le:3.6391791701316833e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.9903060913085938e+01,
                      le:3.7524390220642090e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:22., le:1.2254902161657810e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8181818008422852e+01,
                      le:8.0673635005950928e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.6222564697265625e+01,
                      le:1.5841359272599220e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:82., le:8.0088242888450623e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.2888889312744141e+01,
                      le:4.2000001668930054e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.1965200195312500e+03,
                      le:3.7999999523162842e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2536451416015625e+03,
                      le:8.3026234060525894e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.1751124267578125e+03,
                      le:3.0549690127372742e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.0758688964843750e+03,
                      le:2.1564543247222900e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.0747138671875000e+03,
                      le:3.8421875238418579e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.5716523742675781e+02,
                      le:1.2990196235477924e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.4451281738281250e+02,
                      le:1.3062187433242798e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:54., le:3.1307083368301392e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.6994844055175781e+02,
                      le:1.0219900310039520e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.4842105865478516e+01,
                      le:3.7000000476837158e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.4222221374511719e+01,
                      le:2.7754411101341248e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.4676011657714844e+02,
                      le:3.7554222345352173e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.3636363983154297e+01,
                      le:9.6875000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.4261189270019531e+02,
                      le:3.8245278596878052e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.1027067871093750e+03,
                      le:3.6650201678276062e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:9.0179211425781250e+02,
                      le:4.1272602975368500e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:294., le:6.3670337200164795e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.2637249755859375e+02,
                      le:3.7116050720214844e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:6.9474133300781250e+02,
                      le:6.8999999761581421e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.1599998474121094e+01,
                      le:1.4141646027565002e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.6398537597656250e+03,
                      le:3.4239825606346130e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.7599998474121094e+01,
                      le:2.8830462694168091e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5., le:1.4311452396214008e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.6073725585937500e+03,
                      le:1.3266327977180481e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.2766926574707031e+02,
                      le:4.1035163402557373e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.4641389160156250e+03,
                      le:2.9311251640319824e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.3736435546875000e+04,
                      le:3.6951142549514771e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.4836574707031250e+03,
                      le:3.1749546527862549e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.5973968505859375e+02,
                      le:1.9367160275578499e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.3217500305175781e+02,
                      le:3.7999999523162842e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.5076919555664062e+01,
                      le:3.8999998569488525e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.4527023315429688e+01,
                      le:5.9562679380178452e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.4652172088623047e+01,
                      le:4.0594294667243958e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:1.6227272033691406e+01,
                      le:3.9499998092651367e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9.6666669845581055e+00,
                      le:9.6813729032874107e-03 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:11., le:4.1025450825691223e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.4784361572265625e+03,
                      le:3.3383287489414215e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.1643917236328125e+03,
                      le:1.9607843831181526e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1146632080078125e+03,
                      le:4.1413027048110962e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1213201904296875e+03,
                      le:3.7556976079940796e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:9., le:3.8584063053131104e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.0521376037597656e+02,
                      le:1.2214052677154541e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.4692306518554688e+01,
                      le:3.2999998331069946e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.1022987365722656e+01,
                      le:4.2454943060874939e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.4166375732421875e+02,
                      le:2.2132351994514465e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.6343728637695312e+02,
                      le:6.0416668653488159e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5.5960590362548828e+01,
                      le:3.8291296362876892e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.4764540100097656e+02,
                      le:3.5371816158294678e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.9917703247070312e+02,
                      le:2.1345034241676331e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.6703933715820312e+02,
                      le:4.1285979747772217e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:65., le:3.6894443631172180e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3136871093750000e+04,
                      le:1.5318627469241619e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.6727450561523438e+02,
                      le:3.7492018938064575e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:24., le:1.0375817120075226e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.6371810913085938e+02,
                      le:4.2732024192810059e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.4992727661132812e+02,
                      le:2.6999998092651367e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.3319999694824219e+02,
                      le:3.6260128021240234e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.9328469848632812e+02,
                      le:3.4827393293380737e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:145., le:6.3999998569488525e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.2852190429687500e+04,
                      le:8.2312092185020447e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.4380000305175781e+02,
                      le:4.5087426900863647e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.2504953765869141e+02,
                      le:4.2206969112157822e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.2935804748535156e+02,
                      le:2.8000000119209290e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:17., le:-3.3630797266960144e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:4.5468013763427734e+01,
                      le:2.9642915725708008e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.3421052932739258e+01,
                      le:6.4602404832839966e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:33., le:1.1740195751190186e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2748359375000000e+04,
                      le:1.4870902895927429e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.9007061767578125e+02,
                      le:3.0706697702407837e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.7530584716796875e+02,
                      le:3.9679947495460510e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.0181819915771484e+01,
                      le:2.0762351155281067e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1913746093750000e+04,
                      le:4.8985031247138977e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1907442382812500e+04,
                      le:3.5296949744224548e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:17., le:5.2798193693161011e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.0875087890625000e+03,
                      le:1.1397059075534344e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.9880313720703125e+03,
                      le:1.2920033931732178e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6424758300781250e+03,
                      le:3.8808527588844299e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.6276254272460938e+02,
                      le:3.9374983310699463e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7240908813476562e+02,
                      le:7.7696077525615692e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:176., le:1.1570625305175781e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.8000001907348633e+00,
                      le:4.6250436455011368e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:10., le:8.9112496376037598e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.7901467285156250e+03,
                      le:1.1156045645475388e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.8704650878906250e+02,
                      le:8.5294120013713837e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:170., le:3.8602940738201141e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.6409361572265625e+03,
                      le:2.6880067586898804e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.4520219726562500e+03,
                      le:4.2199802398681641e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1453., le:1.4828431606292725e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.2518327331542969e+02,
                      le:3.5637858510017395e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:210., le:3.3529788255691528e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:41., le:2.4705882370471954e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.0204791259765625e+02,
                      le:1.4712628722190857e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:45., le:1.5439215302467346e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.7916668701171875e+02,
                      le:7.4000000953674316e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:12., le:1.9787745177745819e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.6930010986328125e+02,
                      le:1.3140249252319336e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.9164636230468750e+02,
                      le:3.0269607901573181e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:7.5098495483398438e+01,
                      le:2.2003757953643799e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.6877193450927734e+01,
                      le:1.3805882632732391e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.2500000000000000e+00,
                      le:3.9063590764999390e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.6666665077209473e+00,
                      le:8.3500003814697266e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.7399999618530273e+01,
                      le:3.8151478767395020e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:5., le:3.7693315744400024e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:9.1102561950683594e+01,
                      le:1.2259916961193085e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:78., le:2.2431399673223495e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.3524389648437500e+02,
                      le:3.9158579707145691e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.5382214355468750e+02,
                      le:3.1926710158586502e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.9200000762939453e+01,
                      le:1.8026959896087646e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:10., le:3.7672454118728638e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.1751544189453125e+02,
                      le:3.8168403506278992e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.1189476013183594e+01,
                      le:3.8175490498542786e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.8688687133789062e+02,
                      le:3.6471343040466309e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.1314010620117188e+01,
                      le:4.0079623460769653e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3384614944458008e+01,
                      le:2.3406863212585449e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.6175823211669922e+01,
                      le:6.2593728303909302e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.7763311767578125e+02,
                      le:3.6872845888137817e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.5117645263671875e+01,
                      le:4.1195172071456909e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.5073725891113281e+02,
                      le:2.5723040103912354e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.1551612091064453e+02,
                      le:1.2890353798866272e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.1289474487304688e+01,
                      le:3.2482314109802246e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.4028572082519531e+01,
                      le:4.1648018360137939e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:70., le:5.3125000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.9461540222167969e+01,
                      le:3.7920206785202026e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:13., le:1.4199714362621307e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.3687812500000000e+04,
                      le:3.6810472607612610e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.4322964843750000e+04,
                      le:1.1516696959733963e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4800148437500000e+04,
                      le:8.4803923964500427e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.4486886718750000e+04,
                      le:4.2340263724327087e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.4405203125000000e+04,
                      le:3.2932776212692261e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.4404226562500000e+04,
                      le:-2.1654438972473145e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.9275863647460938e+01,
                      le:6.8811997771263123e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.7071428298950195e+01,
                      le:3.5115307569503784e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.6666666030883789e+01,
                      le:9.3301245942711830e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4394390625000000e+04,
                      le:5.1348038017749786e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.4296273437500000e+04,
                      le:4.8865735530853271e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.4183709960937500e+04,
                      le:4.9548852443695068e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.0178007812500000e+04,
                      le:2.4841496348381042e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.1172000122070312e+02,
                      le:2.4444444477558136e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.8000001907348633e+00,
                      le:6.3943758606910706e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.1103092956542969e+02,
                      le:4.8839867115020752e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5445161437988281e+02,
                      le:9.8334856331348419e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.5301298522949219e+02,
                      le:4.7000002861022949e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:154., le:9.7928017377853394e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5., le:3.6887258291244507e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.7713940429687500e+02,
                      le:5.2122518420219421e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.5638684082031250e+02,
                      le:-5.1454603672027588e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:250., le:4.9975490570068359e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.4766230773925781e+02,
                      le:3.3783888816833496e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.6445114135742188e+02,
                      le:4.0625000000000000e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.6227999877929688e+02,
                      le:4.0134805440902710e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:25., le:1.9999998807907104e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:41., le:4.1764706373214722e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.2295710754394531e+02,
                      le:4.1429740190505981e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.6934153747558594e+02,
                      le:3.4926515817642212e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7535838317871094e+02,
                      le:3.5281860828399658e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.1851852416992188e+01,
                      le:2.2499999403953552e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:7.6025970458984375e+01,
                      le:8.7500000000000000e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:7.5500000000000000e+01,
                      le:5.0000000000000000e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.7500488281250000e+02,
                      le:2.8313273191452026e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.3349580383300781e+02,
                      le:1.6952533274888992e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:37., le:3.6233830451965332e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.1917041015625000e+02,
                      le:4.9572223424911499e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1903636169433594e+02,
                      le:4.7156861424446106e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:217., le:4.4928431510925293e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.0619137573242188e+02,
                      le:3.6220377683639526e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.0736761474609375e+02,
                      le:2.5314542651176453e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.3729167938232422e+01,
                      le:3.0234360694885254e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.7410257339477539e+01,
                      le:1.4840686321258545e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:12., le:3.5493582487106323e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.9309207153320312e+02,
                      le:-3.5301342010498047e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.9441326904296875e+02,
                      le:1.5674018859863281e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8625213623046875e+02,
                      le:2.7418300509452820e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5013139343261719e+02,
                      le:5.1027558743953705e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.3250000000000000e+02,
                      le:2.5473856925964355e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.1574073791503906e+01,
                      le:4.0775829553604126e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.8873565673828125e+01,
                      le:3.8496583700180054e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2652165527343750e+03,
                      le:3.5811305046081543e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.5634289550781250e+02,
                      le:2.2744868695735931e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.0917419433593750e+02,
                      le:2.8862160444259644e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.4572564697265625e+02,
                      le:2.2642973065376282e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.1654545593261719e+02,
                      le:3.3677497506141663e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8166666030883789e+01,
                      le:3.3533003926277161e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:12., le:1.9999998807907104e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.1022935485839844e+02,
                      le:5.1907682418823242e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.1008332824707031e+02,
                      le:4.0077611804008484e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.2001407623291016e+01,
                      le:4.9031846225261688e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.7076923370361328e+01,
                      le:2.7367559075355530e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:26., le:7.8125000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.6702510833740234e+01,
                      le:2.5416964292526245e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.3800000190734863e+01,
                      le:3.9968138933181763e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.8600000381469727e+01,
                      le:2.1000000834465027e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.3541239929199219e+02,
                      le:9.1103717684745789e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.4247978210449219e+01,
                      le:3.4773188829421997e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:4.0943859100341797e+01,
                      le:3.0899927020072937e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.5599998474121094e+01,
                      le:9.7303919494152069e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:11., le:9.6160128712654114e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7., le:5.4779410362243652e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.0519905090332031e+02,
                      le:9.4999998807907104e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.0506698608398438e+02,
                      le:1.3276144862174988e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.0328697204589844e+02,
                      le:2.9238843917846680e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:4.8216186523437500e+02,
                      le:-8.0391430854797363e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.1311706542968750e+02,
                      le:1.4526143670082092e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.0236364746093750e+02,
                      le:3.5668277740478516e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.0095237731933594e+01,
                      le:4.1904944181442261e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:21., le:3.5694140195846558e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:22., le:3.6374673247337341e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.7168518066406250e+02,
                      le:1.0571895539760590e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:8.7541679382324219e+01,
                      le:4.4874346256256104e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.0791666030883789e+01,
                      le:1.5330882370471954e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.5166666984558105e+01,
                      le:2.8157889842987061e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.1555555343627930e+01,
                      le:1.7679738998413086e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.9333335876464844e+01,
                      le:2.7312558889389038e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6., le:2.4250823259353638e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.7939953613281250e+02,
                      le:2.8806671500205994e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.3192864990234375e+02,
                      le:2.6536172255873680e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.0016807556152344e+01,
                      le:3.5513728857040405e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.9044445037841797e+01,
                      le:2.5999999046325684e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.3181819915771484e+01,
                      le:1.8500000238418579e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:11., le:5.1968336105346680e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.7607143402099609e+01,
                      le:2.0857843756675720e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.9306121826171875e+01,
                      le:1.7567206174135208e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:49., le:-3.1124081611633301e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7., le:6.0000002384185791e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:5.3333334922790527e+00,
                      le:4.4730391353368759e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6., le:3.8788875937461853e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.0817248535156250e+02,
                      le:2.9270946979522705e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:18., le:3.0720424652099609e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.0283190917968750e+02,
                      le:3.3905228972434998e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.9054504394531250e+02,
                      le:4.7303922474384308e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.8965350341796875e+02,
                      le:2.9989051818847656e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4.1400001525878906e+01,
                      le:2.5000000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.8666666030883789e+01,
                      le:3.8505074381828308e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.5833703613281250e+03,
                      le:2.2999998927116394e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.2030130004882812e+02,
                      le:2.1139705181121826e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:399., le:3.4906584024429321e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:27., le:3.5914570093154907e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.7304187011718750e+03,
                      le:3.3169934153556824e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.3754208984375000e+03,
                      le:3.0420750379562378e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.2954143066406250e+03,
                      le:2.4000000953674316e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2285714149475098e+01,
                      le:4.7062766551971436e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:7., le:7.8125000000000000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.2902500000000000e+03,
                      le:5.5754148960113525e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.2912050781250000e+03,
                      le:1.1292351782321930e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:8.2128601074218750e+01,
                      le:3.1000000238418579e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:11., le:1.6446077823638916e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.6695236206054688e+01,
                      le:3.9014464616775513e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.2161958007812500e+03,
                      le:1.3988749980926514e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.0912561035156250e+02,
                      le:1.4004688262939453e+00 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.0827043151855469e+02,
                      le:3.7747073173522949e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.9421052932739258e+01,
                      le:3.8608294725418091e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.7111110687255859e+01,
                      le:9.8391586542129517e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:18., le:3.7569773197174072e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:9.6060607910156250e+01,
                      le:3.0457514524459839e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.5687500000000000e+01,
                      le:3.1643259525299072e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:95., le:9.7000002861022949e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.3417556762695312e+02,
                      le:3.7759450078010559e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.8119998931884766e+01,
                      le:3.3013181686401367e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.8243589401245117e+01,
                      le:3.2503718137741089e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1666666984558105e+01,
                      le:3.8099551200866699e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:12., le:1.2692154943943024e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.9989276123046875e+02,
                      le:1.3924342393875122e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.7889474487304688e+02,
                      le:1.2869429588317871e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:38., le:4.0231966972351074e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.8323230743408203e+01,
                      le:3.1785458326339722e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.6142856597900391e+01,
                      le:9.5883548259735107e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:14., le:3.8004770874977112e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:33., le:3.8791733980178833e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.0517324218750000e+04,
                      le:1.1340662837028503e-01 }
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.3526269531250000e+04,
                      le:1.1535947024822235e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.6073188476562500e+03,
                      le:9.3913398683071136e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.4983959960937500e+03,
                      le:8.6642161011695862e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6.2578510742187500e+03,
                      le:4.1408997774124146e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.2702656250000000e+03,
                      le:3.8682693243026733e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6.1991411132812500e+03,
                      le:3.7911313772201538e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6.1873593750000000e+03,
                      le:2.8504222631454468e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.9784702148437500e+03,
                      le:8.5416667163372040e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.8353652343750000e+03,
                      le:3.8231128454208374e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4521191406250000e+02,
                      le:3.7397116422653198e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.1260000610351562e+02,
                      le:8.2107847556471825e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.5058823585510254e+01,
                      le:1.0903412848711014e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.5133333206176758e+01,
                      le:4.4111913442611694e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:15., le:3.6324864625930786e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.5094337463378906e+01,
                      le:3.8380461931228638e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.4315788269042969e+01,
                      le:3.1722956895828247e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.6058822631835938e+01,
                      le:7.9511441290378571e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:34., le:4.6078432351350784e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9., le:3.5808056592941284e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.0246041870117188e+02,
                      le:3.6414563655853271e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.6667443847656250e+02,
                      le:3.7034984678030014e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:257., le:3.6417502164840698e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:21., le:3.7500000000000000e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.8352939605712891e+01,
                      le:3.7000000476837158e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:47., le:3.6732161045074463e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9., le:3.9309558272361755e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.0586441040039062e+02,
                      le:9.1909512877464294e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.4448272705078125e+01,
                      le:3.4712374210357666e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:2.0288888931274414e+01,
                      le:2.2242813110351562e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.1999998092651367e+00,
                      le:6.0500001907348633e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4., le:5.4595023393630981e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:20., le:1.2224510312080383e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.3943022155761719e+02,
                      le:-1.1848473548889160e+00 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:10., le:4.3914869427680969e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.3313043212890625e+02,
                      le:-3.4344479441642761e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.3457142639160156e+02,
                      le:6.3596636056900024e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:7., le:4.2769610881805420e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.7767910156250000e+04,
                      le:4.1653299331665039e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.8018335937500000e+04,
                      le:2.8218954801559448e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.6782719726562500e+03,
                      le:4.5955881476402283e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.7752539062500000e+03,
                      le:3.8529103994369507e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.4350527343750000e+03,
                      le:-1.3826044742017984e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.4231533203125000e+03,
                      le:3.6933982372283936e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.3160568847656250e+03,
                      le:8.6046822369098663e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.7061706542968750e+03,
                      le:3.6257511377334595e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.0933333587646484e+02,
                      le:1.2467320263385773e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.5999999046325684e+00,
                      le:-5.5269891023635864e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.6576770019531250e+02,
                      le:2.4000000953674316e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.9883020019531250e+02,
                      le:2.6909789443016052e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9155389404296875e+02,
                      le:9.5588238909840584e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:44., le:3.1387083530426025e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.0050323486328125e+02,
                      le:2.2724673151969910e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.7915415954589844e+02,
                      le:3.6734095215797424e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.9544872283935547e+01,
                      le:2.1500000357627869e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.1091299438476562e+02,
                      le:1.2393295764923096e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.1107835388183594e+02,
                      le:3.4996619820594788e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.7638095855712891e+01,
                      le:2.4979574978351593e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.5888889312744141e+01,
                      le:3.9891850948333740e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5., le:2.6466503739356995e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.1491596984863281e+02,
                      le:7.0999997854232788e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7.7759399414062500e+01,
                      le:1.0828366130590439e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.0277511596679688e+01,
                      le:2.5735294818878174e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.9837561035156250e+02,
                      le:3.5500341653823853e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.1145454406738281e+02,
                      le:4.6824347972869873e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0179951477050781e+02,
                      le:3.0246216058731079e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.1420150756835938e+02,
                      le:3.6187160015106201e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.0698413848876953e+01,
                      le:3.8808435201644897e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.8773713684082031e+02,
                      le:4.0405598282814026e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5814792968750000e+04,
                      le:1.6997548937797546e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5592007812500000e+04,
                      le:5.3063727915287018e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5102679687500000e+04,
                      le:2.3186942934989929e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.5103523437500000e+04,
                      le:3.7568300962448120e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.3129152343750000e+04,
                      le:4.6798694133758545e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:229., le:3.3393585681915283e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:1.2970422851562500e+04,
                      le:4.4555775821208954e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.2271031250000000e+04,
                      le:2.9178923368453979e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:250., le:3.9828434586524963e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5., le:4.6370589733123779e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:5.7568981933593750e+02,
                      le:3.1779786944389343e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:5.3474951171875000e+02,
                      le:3.8145160675048828e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:2.2046752929687500e+02,
                      le:9.3750000000000000e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.9059968566894531e+02,
                      le:2.3015993833541870e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.6904812622070312e+02,
                      le:4.1567605733871460e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.6852160644531250e+02,
                      le:4.1451415419578552e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:56., le:4.1328918933868408e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.8784402465820312e+02,
                      le:3.0048853158950806e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.0352194213867188e+02,
                      le:4.7994279861450195e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.4192190551757812e+02,
                      le:1.8977576494216919e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.8970211029052734e+01,
                      le:3.6177748441696167e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.2500000000000000e+00,
                      le:6.7093230783939362e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.5043479919433594e+01,
                      le:2.9950982332229614e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.2178512573242188e+02,
                      le:-2.9701037406921387e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.3212280273437500e+02,
                      le:3.7010885775089264e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1865000152587891e+02,
                      le:3.6250001192092896e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.1801680755615234e+02,
                      le:4.2573529481887817e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:118., le:3.4370914101600647e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5., le:2.8380066156387329e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.4392840576171875e+02,
                      le:3.6084121465682983e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0811589050292969e+02,
                      le:5.1077909767627716e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:107., le:1.3376960158348083e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.9888889312744141e+01,
                      le:5.4325002431869507e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.5934210777282715e+01,
                      le:4.2424726486206055e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:6.5000000000000000e+00,
                      le:2.2673411294817924e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.6333333969116211e+01,
                      le:4.3259806931018829e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6., le:7.9420477151870728e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.5071737670898438e+02,
                      le:2.5999999046325684e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.5102261352539062e+02,
                      le:-1.1976724490523338e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.5200567626953125e+02,
                      le:4.4213145971298218e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.5104348754882812e+02,
                      le:3.5335654020309448e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:46., le:6.8639807403087616e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4.4769917968750000e+04,
                      le:1.5808824449777603e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.8896685546875000e+04,
                      le:3.8865286111831665e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.8300859375000000e+04,
                      le:3.6400911211967468e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.7245591796875000e+04,
                      le:7.5999999046325684e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.7262974609375000e+04,
                      le:4.8715031147003174e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.7257205078125000e+04,
                      le:3.0837416648864746e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.7257134765625000e+04,
                      le:4.1038021445274353e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.7250406250000000e+04,
                      le:3.5759231448173523e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.7004927734375000e+04,
                      le:3.9005717635154724e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:2.6803137207031250e+02,
                      le:4.4744145870208740e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:20., le:3.8601407408714294e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:18., le:3.0000001192092896e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:30., le:4.1820576786994934e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.5746165771484375e+03,
                      le:1.2685294449329376e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.1357745361328125e+03,
                      le:3.6043858528137207e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1284343261718750e+03,
                      le:4.5277369022369385e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0771447753906250e+03,
                      le:1.8259804695844650e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0560377197265625e+03,
                      le:9.6813729032874107e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5.1250000000000000e+01,
                      le:3.8212847709655762e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:2.6399999618530273e+01,
                      le:5.3720626831054688e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5., le:2.0220588892698288e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.2400001525878906e+01,
                      le:1.0049019940197468e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.6888885498046875e+01,
                      le:7.7165037393569946e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.5999999046325684e+00,
                      le:7.1078431792557240e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.3818181991577148e+01,
                      le:9.9264709278941154e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8500000000000000e+01,
                      le:3.7862920761108398e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.4133333206176758e+01,
                      le:3.9122015237808228e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:14., le:3.7738484144210815e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.4347338867187500e+02,
                      le:4.0000000596046448e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.5813690185546875e+02,
                      le:3.8505011796951294e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4837736511230469e+02,
                      le:7.9370915889739990e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3.7989864349365234e+01,
                      le:-5.9147238731384277e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.3228572845458984e+01,
                      le:3.8167029619216919e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.4199999809265137e+01,
                      le:2.1323530003428459e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:16., le:3.5303288698196411e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.2046179199218750e+02,
                      le:2.4829773604869843e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8153846740722656e+01,
                      le:1.7467013001441956e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:12., le:3.8463991880416870e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.1188235473632812e+02,
                      le:7.4142158031463623e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:17., le:5.6000000238418579e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.1877390136718750e+03,
                      le:1.6589662432670593e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.1463394165039062e+02,
                      le:8.6723856627941132e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1139999389648438e+02,
                      le:1.5516309440135956e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5., le:1.5439540147781372e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.0717829895019531e+02,
                      le:4.0093305706977844e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:129., le:1.0710784792900085e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.4023811340332031e+01,
                      le:3.6089918017387390e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:84., le:4.1448432207107544e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.0564729003906250e+03,
                      le:8.2491829991340637e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.0860307617187500e+03,
                      le:2.3490939140319824e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.0345474853515625e+03,
                      le:9.5380716025829315e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.1500000000000000e+01,
                      le:1.9593800604343414e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.0075000000000000e+03,
                      le:2.8000000119209290e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.2934524536132812e+01,
                      le:3.8916480541229248e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.9571430206298828e+01,
                      le:9.4362748786807060e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.2199999809265137e+01,
                      le:1.1274510063230991e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:9., le:3.4999999403953552e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:47., le:3.8990357518196106e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.0025271484375000e+04,
                      le:3.0901724100112915e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.8636424560546875e+03,
                      le:2.2999998927116394e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.6455528564453125e+03,
                      le:2.9193365573883057e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1122., le:1.8750341609120369e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.5878454589843750e+02,
                      le:1.7491829395294189e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.1223449707031250e+02,
                      le:1.0261437296867371e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.9903921508789062e+02,
                      le:4.0215983986854553e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.9117645263671875e+01,
                      le:9.1870918869972229e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:17., le:1.2254902161657810e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2450658416748047e+02,
                      le:3.6186748743057251e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:5.4969696044921875e+01,
                      le:3.1250000000000000e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.6042856216430664e+01,
                      le:8.1862747669219971e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.0086959838867188e+01,
                      le:1.2792935967445374e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:22., le:3.0034053325653076e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.2170491027832031e+02,
                      le:4.8786926269531250e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.7780357360839844e+02,
                      le:1.7977941036224365e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.6211042785644531e+02,
                      le:6.7133251577615738e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5762872314453125e+02,
                      le:1.6294102370738983e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.3444442749023438e+01,
                      le:3.0887281894683838e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.6133333206176758e+01,
                      le:4.6973735094070435e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.3333333969116211e+01,
                      le:7.2705297470092773e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:69., le:1.9285130500793457e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2195059204101562e+02,
                      le:1.3379940390586853e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.0329708862304688e+02,
                      le:5.0122551620006561e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:4.4595237731933594e+01,
                      le:2.9711714386940002e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.6177776336669922e+01,
                      le:3.2709556818008423e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.9055557250976562e+01,
                      le:9.7875818610191345e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:3.4666667938232422e+01,
                      le:3.5404950380325317e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6.5999999046325684e+00,
                      le:-2.0950684547424316e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.3500000000000000e+01,
                      le:2.8731563091278076e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2533333778381348e+01,
                      le:3.0205571651458740e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5., le:3.5863101482391357e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:10., le:8.7500000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.6811636352539062e+02,
                      le:1.7889859154820442e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.6773284912109375e+02,
                      le:2.8642445802688599e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.6802951049804688e+02,
                      le:3.6976006627082825e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.6709091186523438e+02,
                      le:3.5478568077087402e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:63., le:3.9438283443450928e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8513955078125000e+04,
                      le:4.4831672310829163e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8271218750000000e+04,
                      le:3.3892974257469177e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8227718750000000e+04,
                      le:3.6510980129241943e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.0674479980468750e+03,
                      le:1.5563726425170898e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.4799864196777344e+02,
                      le:4.3111395835876465e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:8.7701148986816406e+01,
                      le:1.2169117480516434e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.9055557250976562e+01,
                      le:1.0682172141969204e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:58., le:3.6043518781661987e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:7.7705879211425781e+01,
                      le:1.4291875362396240e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.2268657684326172e+01,
                      le:5.5894339084625244e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.3277778625488281e+01,
                      le:4.6440398693084717e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.0130677490234375e+03,
                      le:3.1721705198287964e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.0357527160644531e+02,
                      le:1.8174262344837189e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6.7764648437500000e+01,
                      le:3.4100627899169922e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.4799999237060547e+01,
                      le:1.9484221935272217e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.9659699707031250e+03,
                      le:1.4540196955204010e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.1951219177246094e+02,
                      le:8.2843139767646790e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8802386474609375e+03,
                      le:9.5465689897537231e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6267960937500000e+04,
                      le:3.7626969814300537e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.1434930419921875e+02,
                      le:7.0508986711502075e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.6349989318847656e+02,
                      le:3.6976271867752075e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.4877777099609375e+01,
                      le:1.5863889455795288e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.5468817138671875e+02,
                      le:-6.6159892082214355e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.6369006347656250e+02,
                      le:9.8000001907348633e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.6597924804687500e+02,
                      le:3.9384257793426514e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.4000000953674316e+00,
                      le:9.0716665983200073e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5571777343750000e+04,
                      le:1.8553921580314636e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.5464717773437500e+04,
                      le:4.4587051868438721e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.5465317382812500e+04,
                      le:3.3455885946750641e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.3272494506835938e+02,
                      le:1.4554738998413086e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:14., le:4.0084299445152283e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.2276040649414062e+02,
                      le:5.2433335781097412e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.7053558349609375e+02,
                      le:7.1875000000000000e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.7250000000000000e+01,
                      le:3.5822984576225281e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.8112678527832031e+01,
                      le:3.7113684415817261e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6.8333335876464844e+01,
                      le:4.2753595113754272e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.6666665077209473e+00,
                      le:9.7367501258850098e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.2827604675292969e+02,
                      le:3.7316489219665527e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:17., le:3.2795932888984680e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.1981182861328125e+02,
                      le:4.0669518709182739e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.1901724243164062e+02,
                      le:3.7759450078010559e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:6.6666665077209473e+00,
                      le:7.6999998092651367e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:116., le:2.7650204300880432e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.3939685058593750e+02,
                      le:2.7074041366577148e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.2451879882812500e+02,
                      le:3.9671874046325684e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.9416198730468750e+01,
                      le:3.4070551395416260e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:18., le:6.1000001430511475e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.3666667938232422e+01,
                      le:3.4575021266937256e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.3571428298950195e+01,
                      le:3.8547730445861816e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7., le:3.6640983819961548e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.8152087402343750e+02,
                      le:-3.7794834375381470e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.8060000610351562e+02,
                      le:5.4972910881042480e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5., le:3.1199553608894348e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.3529415893554688e+02,
                      le:1.4481209218502045e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.3133953857421875e+02,
                      le:3.1000000238418579e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.2339837646484375e+02,
                      le:5.1677787303924561e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.1930769348144531e+02,
                      le:6.7705877125263214e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:24., le:3.0397981405258179e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:6., le:3.3525711297988892e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:10., le:4.5540258288383484e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:36., le:3.3121329545974731e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6.5887585937500000e+04,
                      le:2.8623366355895996e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:4.6385527343750000e+04,
                      le:1.5056082978844643e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.4623750000000000e+04,
                      le:3.7999999523162842e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.1119273437500000e+04,
                      le:4.7361928224563599e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.1282445312500000e+04,
                      le:1.4093137346208096e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.0425363281250000e+04,
                      le:1.2659314274787903e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.8020500000000000e+04,
                      le:9.4362748786807060e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.6950619140625000e+04,
                      le:9.7589865326881409e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.5548017578125000e+04,
                      le:8.0603295937180519e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.0372686767578125e+03,
                      le:8.0752251669764519e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4344411621093750e+03,
                      le:3.8323295116424561e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.4308681640625000e+03,
                      le:3.6211031675338745e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.1500000000000000e+01,
                      le:1.4857533574104309e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0862716064453125e+03,
                      le:3.8298714160919189e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0030762939453125e+03,
                      le:3.5466533899307251e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.3203404235839844e+02,
                      le:3.5427707433700562e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0704470825195312e+02,
                      le:3.9415454864501953e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:9.1111114501953125e+01,
                      le:1.9836421310901642e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.8620689392089844e+01,
                      le:4.1406393051147461e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.5188608398437500e+03,
                      le:1.7035417258739471e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3488679504394531e+02,
                      le:5.3348034620285034e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:9.9521278381347656e+01,
                      le:4.0953118354082108e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.0500000000000000e+01,
                      le:1.3558006286621094e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:94., le:8.2107847556471825e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.4710202636718750e+03,
                      le:3.9093512296676636e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:2.4541586914062500e+03,
                      le:3.1250000000000000e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.0857144165039062e+02,
                      le:6.3725491054356098e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0071611328125000e+03,
                      le:3.6683368682861328e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.9813720703125000e+02,
                      le:9.2443332076072693e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:5.6051147460937500e+02,
                      le:3.5881900787353516e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.2928503417968750e+02,
                      le:9.2873126268386841e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:464., le:1.0477940738201141e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:6.9111114501953125e+01,
                      le:9.6929389983415604e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.3060607910156250e+01,
                      le:1.2585784494876862e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:3.1666666030883789e+01,
                      le:7.6798632740974426e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4.3166667938232422e+01,
                      le:1.4170750975608826e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.4173912048339844e+01,
                      le:3.7000000476837158e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.2799999237060547e+01,
                      le:3.1000000238418579e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.3875433349609375e+02,
                      le:2.5999999046325684e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.4450207519531250e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.0968984985351562e+02,
                      le:1.9999999552965164e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:22., le:4.0625000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.9493505859375000e+02,
                      le:6.5008755773305893e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4.6473682403564453e+01,
                      le:4.0330451726913452e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.7379310607910156e+01,
                      le:3.4551203250885010e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2688665771484375e+02,
                      le:1.6828283667564392e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.1797599792480469e+01,
                      le:3.8386744260787964e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:29., le:1.2111928313970566e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.5735847473144531e+01,
                      le:3.9731901884078979e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.6845101928710938e+02,
                      le:3.1000000238418579e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.4659451293945312e+02,
                      le:4.8796647787094116e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.3661470031738281e+02,
                      le:5.0947648286819458e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.2263156890869141e+01,
                      le:3.8623255491256714e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:57., le:9.6241831779479980e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.7301171875000000e+03,
                      le:1.2099672853946686e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.1165322265625000e+03,
                      le:1.1374910175800323e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:2.4043708496093750e+03,
                      le:7.9154353588819504e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.5485222167968750e+03,
                      le:2.1581862866878510e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.4524907226562500e+03,
                      le:3.9551323652267456e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.2015992431640625e+03,
                      le:2.0315685868263245e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.1968399658203125e+03,
                      le:2.0475838333368301e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:14., le:2.4579703807830811e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.3108695983886719e+02,
                      le:7.0000004768371582e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:23., le:1.1124809086322784e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.8181819915771484e+01,
                      le:3.6357563734054565e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:7.8888888359069824e+00,
                      le:6.9852946326136589e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:9., le:8.8235298171639442e-03 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.9332629394531250e+03,
                      le:1.1364869773387909e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2490023193359375e+03,
                      le:7.5285402126610279e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2804882812500000e+03,
                      le:4.0879800915718079e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2585693359375000e+03,
                      le:1.0171568952500820e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.2489321289062500e+03,
                      le:1.3874688148498535e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.1847061157226562e+01,
                      le:8.2107847556471825e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.0285713195800781e+01,
                      le:3.9028000831604004e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2500000000000000e+01,
                      le:4.4792097806930542e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.7895013427734375e+03,
                      le:2.2492499351501465e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.7254885253906250e+03,
                      le:3.7273573875427246e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5488023376464844e+02,
                      le:3.9273357391357422e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.5920915222167969e+02,
                      le:6.5946179628372192e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.5994730224609375e+03,
                      le:6.5059989690780640e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.5662368164062500e+03,
                      le:1.0981282591819763e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:39., le:4.8000001907348633e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0972649383544922e+02,
                      le:9.0686278417706490e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.4393939971923828e+01,
                      le:3.9359354972839355e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.1200000762939453e+01,
                      le:6.9852941669523716e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6., le:7.7205887064337730e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.4442550659179688e+01,
                      le:6.5686278045177460e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.3045074462890625e+01,
                      le:7.6021239161491394e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5., le:3.8656786084175110e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.1429228515625000e+03,
                      le:3.8791894912719727e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.4310192871093750e+02,
                      le:1.0686562061309814e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.6313333129882812e+02,
                      le:4.6568629331886768e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:15., le:9.5618748664855957e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.6351211547851562e+02,
                      le:2.6579225063323975e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.3700622558593750e+02,
                      le:3.7745010852813721e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:322., le:3.8691180944442749e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:34., le:6.1882391571998596e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:32., le:1.7455494403839111e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5024653320312500e+03,
                      le:3.7400528788566589e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.1457985839843750e+03,
                      le:4.2334914207458496e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.1213332519531250e+03,
                      le:3.3418136835098267e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6., le:1.0134039446711540e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.4222221374511719e+01,
                      le:2.0829248428344727e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9., le:3.6877602338790894e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:437., le:2.7527499198913574e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6., le:-1.9800113141536713e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.6740550781250000e+04,
                      le:-2.4168019294738770e+00 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.7241467285156250e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:8.0016833496093750e+02,
                      le:8.0269604921340942e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:2.8885183715820312e+02,
                      le:3.4458267688751221e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.5333333969116211e+01,
                      le:1.0177593678236008e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6., le:-3.1643714904785156e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.4127662658691406e+01,
                      le:2.7052652090787888e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.4561798095703125e+01,
                      le:5.0106309354305267e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.3206893920898438e+01,
                      le:2.1568628028035164e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8.1642860412597656e+01,
                      le:9.0931370854377747e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.4296297073364258e+01,
                      le:2.9523053765296936e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:27., le:7.1875000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.7871384765625000e+04,
                      le:3.1051188707351685e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.4697619628906250e+03,
                      le:2.2999998927116394e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.2704324951171875e+03,
                      le:2.6074343919754028e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1871805419921875e+03,
                      le:3.4068626165390015e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.1840955810546875e+03,
                      le:6.1985623836517334e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.1841762695312500e+03,
                      le:1.8161764740943909e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.0766925048828125e+02,
                      le:2.1999999880790710e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:3.9278198242187500e+02,
                      le:3.5574910044670105e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1455042266845703e+02,
                      le:3.3762413263320923e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:34., le:5.5514708161354065e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.0617142486572266e+02,
                      le:4.4947549700737000e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.9620689392089844e+01,
                      le:1.4203432202339172e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.5743589401245117e+01,
                      le:2.1999999880790710e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.5045686340332031e+02,
                      le:1.0800545662641525e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:9.1408233642578125e+01,
                      le:1.2817354500293732e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.8545455932617188e+01,
                      le:1.6230483353137970e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.4395160675048828e+01,
                      le:3.6143648624420166e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9168067932128906e+01,
                      le:3.9950981736183167e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:24., le:2.7205882593989372e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:5.9615383148193359e+01,
                      le:2.4028800427913666e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:13., le:1.2833169102668762e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.0148571777343750e+02,
                      le:3.2230392098426819e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8745454406738281e+02,
                      le:4.6119190752506256e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.7902040100097656e+02,
                      le:1.2249903753399849e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.7883076477050781e+02,
                      le:1.2336601316928864e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.2085105895996094e+01,
                      le:7.2502061724662781e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:47., le:3.2736647129058838e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.7041027343750000e+04,
                      le:7.9922586679458618e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.9812808227539062e+02,
                      le:3.8357846438884735e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.2056880187988281e+02,
                      le:2.6458192616701126e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6274783325195312e+02,
                      le:3.6892026662826538e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:2.1666666030883789e+01,
                      le:7.4149519205093384e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.8001411437988281e+02,
                      le:1.1609476804733276e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:25., le:8.2107847556471825e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6247427368164062e+02,
                      le:4.1062736511230469e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.0084143066406250e+02,
                      le:3.5614746809005737e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.6805714416503906e+02,
                      le:1.2622549198567867e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.9680000305175781e+01,
                      le:4.0458756685256958e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:25., le:2.9793980717658997e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.0500000000000000e+01,
                      le:1.6089381650090218e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.4891018676757812e+02,
                      le:4.6551796793937683e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.4975903320312500e+02,
                      le:2.1985293924808502e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.5618743896484375e+02,
                      le:3.7406218051910400e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.5070796966552734e+01,
                      le:3.7373834848403931e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.5144695281982422e+01,
                      le:3.7717092037200928e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.1082936096191406e+02,
                      le:3.4169620275497437e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5., le:1.7264556884765625e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.1014746093750000e+02,
                      le:1.0314869135618210e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.7048431640625000e+04,
                      le:2.2999998927116394e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.7203552246093750e+02,
                      le:2.3815359175205231e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.7090852355957031e+02,
                      le:1.7647059634327888e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.0888889312744141e+01,
                      le:1.7156863585114479e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:3.1200000762939453e+01,
                      le:4.0625000000000000e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.4325000000000000e+02,
                      le:1.3238833844661713e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:8., le:3.7363338470458984e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.6916218750000000e+04,
                      le:9.2279411852359772e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.3230682373046875e+02,
                      le:5.9517890214920044e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.6292486572265625e+02,
                      le:3.7552794814109802e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:45., le:3.9499998092651367e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.5559289550781250e+02,
                      le:6.1588644981384277e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.8899999618530273e+01,
                      le:4.1850194334983826e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:20., le:2.7144327163696289e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.6627289062500000e+04,
                      le:1.1100801825523376e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.2863061523437500e+02,
                      le:3.6765405535697937e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4964761352539062e+02,
                      le:6.3848040997982025e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.7978738403320312e+02,
                      le:4.0852040052413940e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.6180266601562500e+04,
                      le:4.9860286712646484e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6176060546875000e+04,
                      le:3.7521615624427795e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:20., le:3.0269607901573181e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5691941406250000e+04,
                      le:8.4191173315048218e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.5362066406250000e+04,
                      le:1.2299674749374390e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.5262925781250000e+04,
                      le:4.2898550629615784e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.5261542968750000e+04,
                      le:2.9571080207824707e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.5260824218750000e+04,
                      le:5.4044120013713837e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5058992187500000e+04,
                      le:3.4524148702621460e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.3116282226562500e+04,
                      le:3.6507609486579895e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.2948276367187500e+04,
                      le:3.4241232275962830e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.2923011718750000e+04,
                      le:2.4877451360225677e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:29., le:3.8485959172248840e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.8309944152832031e+02,
                      le:3.5246610641479492e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:181., le:3.9058965444564819e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.2273974609375000e+04,
                      le:3.7863150238990784e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.4522727966308594e+01,
                      le:4.3504901230335236e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:66., le:3.5967731475830078e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:8., le:1.2594561278820038e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.2211269531250000e+04,
                      le:4.5220591127872467e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:67., le:2.9616013169288635e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.1102334594726562e+02,
                      le:3.7953096628189087e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:8.9410255432128906e+01,
                      le:9.3750000000000000e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:7.2666664123535156e+01,
                      le:4.6817809343338013e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:1.0222222328186035e+01,
                      le:3.4776514768600464e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.4948507690429688e+02,
                      le:8.1495098769664764e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.3639999389648438e+02,
                      le:3.7182238698005676e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5., le:3.7223103642463684e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.5666666984558105e+01,
                      le:8.4375000000000000e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:6.5999999046325684e+00,
                      le:5.9846773743629456e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5., le:2.8680756688117981e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:17., le:2.7321145534515381e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.0849230957031250e+02,
                      le:3.1455081701278687e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.3862403869628906e+02,
                      le:3.9669775962829590e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.3505473327636719e+02,
                      le:4.3034261465072632e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.9639999389648438e+01,
                      le:4.2385089397430420e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.9735294342041016e+01,
                      le:3.9634299278259277e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.4355731964111328e+01,
                      le:3.0420750379562378e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:11., le:9.1536186635494232e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7545454025268555e+01,
                      le:4.0148444473743439e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.4133333206176758e+01,
                      le:4.4791787862777710e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.3399999618530273e+01,
                      le:3.2156860828399658e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1108695983886719e+02,
                      le:1.1764706112444401e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:23., le:2.0098039880394936e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1090909957885742e+01,
                      le:3.0804738402366638e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.3333330154418945e+00,
                      le:3.9229303598403931e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6., le:-1.1261842250823975e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.8388854980468750e+02,
                      le:2.9880169034004211e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.5250677490234375e+02,
                      le:3.8736093044281006e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.7968237304687500e+02,
                      le:4.1807353496551514e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.2859304809570312e+02,
                      le:4.0073528885841370e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.3196720123291016e+01,
                      le:1.9093137979507446e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.0322032928466797e+01,
                      le:4.1420318186283112e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.9964538574218750e+01,
                      le:3.7523426115512848e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:9.6000003814697266e+00,
                      le:3.3834302425384521e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4.3173912048339844e+01,
                      le:2.6999998092651367e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.9272727966308594e+02,
                      le:4.6172386407852173e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:11., le:3.0479857325553894e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.1955242919921875e+02,
                      le:2.8646516799926758e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.8074577331542969e+01,
                      le:2.8391444683074951e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.5121215820312500e+01,
                      le:3.2931294292211533e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:6.3333332061767578e+01,
                      le:9.6899420022964478e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6., le:4.6776962280273438e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:37., le:4.4468954205513000e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.9086993408203125e+02,
                      le:-2.5571670532226562e+00 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:22., le:2.7176472544670105e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.9634124755859375e+02,
                      le:1.5000000596046448e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:2.6100000381469727e+01,
                      le:5.1044774055480957e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:20., le:4.6055299043655396e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.9145635986328125e+02,
                      le:3.4560716152191162e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7., le:3.4449756145477295e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.9153802490234375e+02,
                      le:1.8703176081180573e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.4383053588867188e+02,
                      le:3.8097214698791504e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.6927142333984375e+02,
                      le:3.7633514404296875e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.5840686035156250e+02,
                      le:4.1155910491943359e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5959405517578125e+02,
                      le:3.4560281038284302e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.5915396118164062e+02,
                      le:9.7772657871246338e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.7812500000000000e+02,
                      le:3.7435984611511230e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.9527503967285156e+02,
                      le:3.1225490570068359e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:9.3333330154418945e+00,
                      le:1.1907936632633209e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:6., le:2.9044118523597717e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.5058822631835938e+01,
                      le:3.9535701274871826e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:1.6125000000000000e+01,
                      le:4.3027061223983765e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:16., le:3.0915033817291260e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.5500000000000000e+01,
                      le:3.0751794576644897e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:8.6333335876464844e+01,
                      le:-7.2768199443817139e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6., le:3.1499999761581421e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.8565686035156250e+02,
                      le:2.2999998927116394e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8195956420898438e+02,
                      le:2.7329716831445694e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:5.5425430297851562e+01,
                      le:2.7720692753791809e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:13., le:4.0036764740943909e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:49., le:4.2544934153556824e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:142., le:4.2928922176361084e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:12., le:3.7127286195755005e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
