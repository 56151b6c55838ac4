<?xml version="1.0"?>
<!--  provenance: {"export":{"code_version":"aero-host 0.1.0 chain 1","mesh_statistics":{"cases":[{"case":"clean-m0.800-a+5.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":276,"mesh_cells":31349,"mesh_nodes":7537,"residual_drop":3.0159421000982145,"unconverged_coefficient_spread":null,"wall_seconds":6.940406308},"status":"Reused"},{"case":"sideslip-m0.800-a+5.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":156,"mesh_cells":64394,"mesh_nodes":13783,"residual_drop":3.01607993367043,"unconverged_coefficient_spread":null,"wall_seconds":10.964366505},"status":"Reused"},{"case":"bodyflap-m0.800-a+5.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":254,"mesh_cells":31481,"mesh_nodes":7561,"residual_drop":3.0013323053118257,"unconverged_coefficient_spread":null,"wall_seconds":8.874583823},"status":"Reused"},{"case":"elevon-m0.800-a+5.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":157,"mesh_cells":64882,"mesh_nodes":13860,"residual_drop":3.0147130886389206,"unconverged_coefficient_spread":null,"wall_seconds":30.553335808},"status":"Reused"},{"case":"elevon-m0.800-a+5.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":157,"mesh_cells":64756,"mesh_nodes":13842,"residual_drop":3.024897319252658,"unconverged_coefficient_spread":null,"wall_seconds":21.726699129},"status":"Reused"},{"case":"elevon-m0.800-a+5.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":152,"mesh_cells":65128,"mesh_nodes":13907,"residual_drop":3.000960948584556,"unconverged_coefficient_spread":null,"wall_seconds":16.210075274},"status":"Reused"},{"case":"rudder-m0.800-a+5.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":98,"iterations":154,"mesh_cells":65700,"mesh_nodes":13994,"residual_drop":3.012146713891049,"unconverged_coefficient_spread":null,"wall_seconds":24.817135559},"status":"Reused"},{"case":"machstep-m0.750-a+5.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":295,"mesh_cells":31349,"mesh_nodes":7537,"residual_drop":3.0221012253860144,"unconverged_coefficient_spread":null,"wall_seconds":12.083688342},"status":"Reused"},{"case":"machstep-m0.750-a+5.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":163,"mesh_cells":64394,"mesh_nodes":13783,"residual_drop":3.0396397430086153,"unconverged_coefficient_spread":null,"wall_seconds":19.834149362},"status":"Reused"},{"case":"clean-m0.800-a+10.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":272,"mesh_cells":31349,"mesh_nodes":7537,"residual_drop":3.0270390362744193,"unconverged_coefficient_spread":null,"wall_seconds":10.553774173},"status":"Reused"},{"case":"sideslip-m0.800-a+10.00-b+2.00","stats":{"friction_nonfinite_triangles":25,"iterations":150,"mesh_cells":64394,"mesh_nodes":13783,"residual_drop":3.005251805326392,"unconverged_coefficient_spread":null,"wall_seconds":18.14057355},"status":"Reused"},{"case":"bodyflap-m0.800-a+10.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":238,"mesh_cells":31481,"mesh_nodes":7561,"residual_drop":3.026955236747205,"unconverged_coefficient_spread":null,"wall_seconds":4.9518331920000005},"status":"Reused"},{"case":"elevon-m0.800-a+10.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":151,"mesh_cells":64882,"mesh_nodes":13860,"residual_drop":3.0281393277318034,"unconverged_coefficient_spread":null,"wall_seconds":44.408463374},"status":"Reused"},{"case":"elevon-m0.800-a+10.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":151,"mesh_cells":64756,"mesh_nodes":13842,"residual_drop":3.0042183707474743,"unconverged_coefficient_spread":null,"wall_seconds":24.9209015},"status":"Reused"},{"case":"elevon-m0.800-a+10.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":151,"mesh_cells":65128,"mesh_nodes":13907,"residual_drop":3.0118811350407957,"unconverged_coefficient_spread":null,"wall_seconds":19.196038222},"status":"Reused"},{"case":"rudder-m0.800-a+10.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":156,"mesh_cells":65700,"mesh_nodes":13994,"residual_drop":3.07709777588749,"unconverged_coefficient_spread":null,"wall_seconds":18.548162802},"status":"Reused"},{"case":"machstep-m0.750-a+10.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":290,"mesh_cells":31349,"mesh_nodes":7537,"residual_drop":3.030447913817342,"unconverged_coefficient_spread":null,"wall_seconds":12.476938942},"status":"Reused"},{"case":"machstep-m0.750-a+10.00-b+2.00","stats":{"friction_nonfinite_triangles":24,"iterations":158,"mesh_cells":64394,"mesh_nodes":13783,"residual_drop":3.002193852403892,"unconverged_coefficient_spread":null,"wall_seconds":24.975464882},"status":"Reused"},{"case":"clean-m0.800-a+15.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":272,"mesh_cells":31349,"mesh_nodes":7537,"residual_drop":3.0319136410531047,"unconverged_coefficient_spread":null,"wall_seconds":10.423345148},"status":"Reused"},{"case":"sideslip-m0.800-a+15.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":152,"mesh_cells":64394,"mesh_nodes":13783,"residual_drop":3.0273463691047846,"unconverged_coefficient_spread":null,"wall_seconds":17.500150532},"status":"Reused"},{"case":"bodyflap-m0.800-a+15.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":252,"mesh_cells":31481,"mesh_nodes":7561,"residual_drop":3.0325110115288507,"unconverged_coefficient_spread":null,"wall_seconds":12.472049828},"status":"Reused"},{"case":"elevon-m0.800-a+15.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":149,"mesh_cells":64882,"mesh_nodes":13860,"residual_drop":3.003933296941643,"unconverged_coefficient_spread":null,"wall_seconds":19.221560138},"status":"Reused"},{"case":"elevon-m0.800-a+15.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":154,"mesh_cells":64756,"mesh_nodes":13842,"residual_drop":3.0057321203684877,"unconverged_coefficient_spread":null,"wall_seconds":18.165247785},"status":"Reused"},{"case":"elevon-m0.800-a+15.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":149,"mesh_cells":65128,"mesh_nodes":13907,"residual_drop":3.0426787598287137,"unconverged_coefficient_spread":null,"wall_seconds":9.535416265},"status":"Reused"},{"case":"rudder-m0.800-a+15.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":154,"mesh_cells":65700,"mesh_nodes":13994,"residual_drop":3.004676596973847,"unconverged_coefficient_spread":null,"wall_seconds":8.012880788},"status":"Reused"},{"case":"machstep-m0.750-a+15.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":290,"mesh_cells":31349,"mesh_nodes":7537,"residual_drop":3.0494667625509786,"unconverged_coefficient_spread":null,"wall_seconds":4.860707703},"status":"Reused"},{"case":"machstep-m0.750-a+15.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":160,"mesh_cells":64394,"mesh_nodes":13783,"residual_drop":3.0382663890747934,"unconverged_coefficient_spread":null,"wall_seconds":7.763262222},"status":"Reused"},{"case":"clean-m1.200-a+5.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":223,"mesh_cells":100503,"mesh_nodes":20328,"residual_drop":3.0162240191981904,"unconverged_coefficient_spread":null,"wall_seconds":13.555621589},"status":"Reused"},{"case":"sideslip-m1.200-a+5.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":119,"mesh_cells":200657,"mesh_nodes":38254,"residual_drop":3.006358744487084,"unconverged_coefficient_spread":null,"wall_seconds":23.827060021},"status":"Reused"},{"case":"bodyflap-m1.200-a+5.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":210,"mesh_cells":99349,"mesh_nodes":20106,"residual_drop":2.962988366263785,"unconverged_coefficient_spread":null,"wall_seconds":16.736379683},"status":"Reused"},{"case":"elevon-m1.200-a+5.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":127,"mesh_cells":199862,"mesh_nodes":38137,"residual_drop":3.014053096209909,"unconverged_coefficient_spread":null,"wall_seconds":66.463017145},"status":"Reused"},{"case":"elevon-m1.200-a+5.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":117,"mesh_cells":199606,"mesh_nodes":38119,"residual_drop":3.03460847893776,"unconverged_coefficient_spread":null,"wall_seconds":29.69835185},"status":"Reused"},{"case":"elevon-m1.200-a+5.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":112,"mesh_cells":201707,"mesh_nodes":38432,"residual_drop":3.011761762840411,"unconverged_coefficient_spread":null,"wall_seconds":26.964018453},"status":"Reused"},{"case":"rudder-m1.200-a+5.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":117,"mesh_cells":203430,"mesh_nodes":38682,"residual_drop":3.001663836547208,"unconverged_coefficient_spread":null,"wall_seconds":42.927957544},"status":"Reused"},{"case":"machstep-m1.150-a+5.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":213,"mesh_cells":116013,"mesh_nodes":23168,"residual_drop":3.001670343391198,"unconverged_coefficient_spread":null,"wall_seconds":41.105794398},"status":"Reused"},{"case":"machstep-m1.150-a+5.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":119,"mesh_cells":225741,"mesh_nodes":43002,"residual_drop":3.070399271345665,"unconverged_coefficient_spread":null,"wall_seconds":49.149402247},"status":"Reused"},{"case":"clean-m1.200-a+10.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":214,"mesh_cells":100503,"mesh_nodes":20328,"residual_drop":3.0104844054027646,"unconverged_coefficient_spread":null,"wall_seconds":33.00566758},"status":"Reused"},{"case":"sideslip-m1.200-a+10.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":185,"mesh_cells":200657,"mesh_nodes":38254,"residual_drop":2.7827239667439474,"unconverged_coefficient_spread":null,"wall_seconds":29.817463721},"status":"Reused"},{"case":"bodyflap-m1.200-a+10.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":211,"mesh_cells":99349,"mesh_nodes":20106,"residual_drop":3.003740355476445,"unconverged_coefficient_spread":null,"wall_seconds":12.867744907},"status":"Reused"},{"case":"elevon-m1.200-a+10.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":145,"mesh_cells":199862,"mesh_nodes":38137,"residual_drop":3.00079195749243,"unconverged_coefficient_spread":null,"wall_seconds":21.97508065},"status":"Reused"},{"case":"elevon-m1.200-a+10.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":117,"mesh_cells":199606,"mesh_nodes":38119,"residual_drop":3.0102354374250453,"unconverged_coefficient_spread":null,"wall_seconds":37.0035261},"status":"Reused"},{"case":"elevon-m1.200-a+10.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":113,"mesh_cells":201707,"mesh_nodes":38432,"residual_drop":3.0202427280277675,"unconverged_coefficient_spread":null,"wall_seconds":56.081354873},"status":"Reused"},{"case":"rudder-m1.200-a+10.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":117,"mesh_cells":203430,"mesh_nodes":38682,"residual_drop":3.0217785103162575,"unconverged_coefficient_spread":null,"wall_seconds":41.088936832},"status":"Reused"},{"case":"machstep-m1.150-a+10.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":205,"mesh_cells":116013,"mesh_nodes":23168,"residual_drop":3.0022553264529033,"unconverged_coefficient_spread":null,"wall_seconds":37.300715943},"status":"Reused"},{"case":"machstep-m1.150-a+10.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":208,"mesh_cells":225741,"mesh_nodes":43002,"residual_drop":2.88472025397554,"unconverged_coefficient_spread":null,"wall_seconds":59.711832664},"status":"Reused"},{"case":"clean-m1.200-a+15.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":225,"mesh_cells":100503,"mesh_nodes":20328,"residual_drop":3.0019392701438004,"unconverged_coefficient_spread":null,"wall_seconds":35.291754433},"status":"Reused"},{"case":"sideslip-m1.200-a+15.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":190,"mesh_cells":200657,"mesh_nodes":38254,"residual_drop":2.672405596171945,"unconverged_coefficient_spread":null,"wall_seconds":77.68624189},"status":"Reused"},{"case":"bodyflap-m1.200-a+15.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":253,"mesh_cells":99349,"mesh_nodes":20106,"residual_drop":2.751239495222616,"unconverged_coefficient_spread":null,"wall_seconds":19.763171353},"status":"Reused"},{"case":"elevon-m1.200-a+15.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":152,"mesh_cells":199862,"mesh_nodes":38137,"residual_drop":3.009982526213886,"unconverged_coefficient_spread":null,"wall_seconds":63.354742277},"status":"Reused"},{"case":"elevon-m1.200-a+15.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":179,"mesh_cells":199606,"mesh_nodes":38119,"residual_drop":2.8144985701222405,"unconverged_coefficient_spread":null,"wall_seconds":43.970925363},"status":"Reused"},{"case":"elevon-m1.200-a+15.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":188,"mesh_cells":201707,"mesh_nodes":38432,"residual_drop":2.601484169564781,"unconverged_coefficient_spread":null,"wall_seconds":34.332796021},"status":"Reused"},{"case":"rudder-m1.200-a+15.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":189,"mesh_cells":203430,"mesh_nodes":38682,"residual_drop":2.5851313215550555,"unconverged_coefficient_spread":null,"wall_seconds":49.938267483},"status":"Reused"},{"case":"machstep-m1.150-a+15.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":263,"mesh_cells":116013,"mesh_nodes":23168,"residual_drop":2.579507816525883,"unconverged_coefficient_spread":null,"wall_seconds":46.309665875},"status":"Reused"},{"case":"machstep-m1.150-a+15.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":176,"mesh_cells":225741,"mesh_nodes":43002,"residual_drop":2.7821514188459986,"unconverged_coefficient_spread":null,"wall_seconds":38.734141212},"status":"Reused"},{"case":"clean-m2.000-a+5.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":199,"mesh_cells":53937,"mesh_nodes":11561,"residual_drop":3.0146745763366947,"unconverged_coefficient_spread":null,"wall_seconds":6.551197715},"status":"Reused"},{"case":"sideslip-m2.000-a+5.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":113,"mesh_cells":113092,"mesh_nodes":22152,"residual_drop":3.0190271444645833,"unconverged_coefficient_spread":null,"wall_seconds":15.701480188},"status":"Reused"},{"case":"bodyflap-m2.000-a+5.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":231,"mesh_cells":55769,"mesh_nodes":11871,"residual_drop":2.684780662042512,"unconverged_coefficient_spread":null,"wall_seconds":17.10585255},"status":"Reused"},{"case":"elevon-m2.000-a+5.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":961,"mesh_cells":111231,"mesh_nodes":21851,"residual_drop":2.0629563832907034,"unconverged_coefficient_spread":null,"wall_seconds":60.91624595},"status":"Computed"},{"case":"elevon-m2.000-a+5.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":104,"mesh_cells":112694,"mesh_nodes":22081,"residual_drop":3.0248211651691173,"unconverged_coefficient_spread":null,"wall_seconds":29.005985122},"status":"Reused"},{"case":"elevon-m2.000-a+5.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":115,"mesh_cells":110849,"mesh_nodes":21776,"residual_drop":3.004500678204006,"unconverged_coefficient_spread":null,"wall_seconds":26.672218966},"status":"Reused"},{"case":"rudder-m2.000-a+5.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":113,"mesh_cells":112275,"mesh_nodes":22018,"residual_drop":3.0185523346511753,"unconverged_coefficient_spread":null,"wall_seconds":25.626158868},"status":"Reused"},{"case":"machstep-m1.950-a+5.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":234,"mesh_cells":52422,"mesh_nodes":11332,"residual_drop":2.9600351687481146,"unconverged_coefficient_spread":null,"wall_seconds":6.749475211},"status":"Reused"},{"case":"machstep-m1.950-a+5.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":106,"mesh_cells":116379,"mesh_nodes":22693,"residual_drop":3.014721362786103,"unconverged_coefficient_spread":null,"wall_seconds":11.926740239},"status":"Reused"},{"case":"clean-m2.000-a+10.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":241,"mesh_cells":53937,"mesh_nodes":11561,"residual_drop":2.870058864542244,"unconverged_coefficient_spread":null,"wall_seconds":7.106482922},"status":"Reused"},{"case":"sideslip-m2.000-a+10.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":164,"mesh_cells":113092,"mesh_nodes":22152,"residual_drop":2.915029550160674,"unconverged_coefficient_spread":null,"wall_seconds":14.342412753},"status":"Reused"},{"case":"bodyflap-m2.000-a+10.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":242,"mesh_cells":55769,"mesh_nodes":11871,"residual_drop":2.6477167247775872,"unconverged_coefficient_spread":null,"wall_seconds":7.87403404},"status":"Reused"},{"case":"elevon-m2.000-a+10.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":184,"mesh_cells":111231,"mesh_nodes":21851,"residual_drop":2.361156588272835,"unconverged_coefficient_spread":null,"wall_seconds":74.593565278},"status":"Reused"},{"case":"elevon-m2.000-a+10.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":111,"mesh_cells":112694,"mesh_nodes":22081,"residual_drop":3.039968219228827,"unconverged_coefficient_spread":null,"wall_seconds":61.996347478},"status":"Reused"},{"case":"elevon-m2.000-a+10.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":149,"mesh_cells":110849,"mesh_nodes":21776,"residual_drop":2.8623409683232883,"unconverged_coefficient_spread":null,"wall_seconds":58.373041782},"status":"Reused"},{"case":"rudder-m2.000-a+10.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":163,"mesh_cells":112275,"mesh_nodes":22018,"residual_drop":2.738326513182914,"unconverged_coefficient_spread":null,"wall_seconds":36.28810807},"status":"Reused"},{"case":"machstep-m1.950-a+10.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":242,"mesh_cells":52422,"mesh_nodes":11332,"residual_drop":2.911352190402034,"unconverged_coefficient_spread":null,"wall_seconds":7.123048781},"status":"Reused"},{"case":"machstep-m1.950-a+10.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":113,"mesh_cells":116379,"mesh_nodes":22693,"residual_drop":3.0826448004281666,"unconverged_coefficient_spread":null,"wall_seconds":11.487184856},"status":"Reused"},{"case":"clean-m2.000-a+15.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":250,"mesh_cells":53937,"mesh_nodes":11561,"residual_drop":1.8743432047799533,"unconverged_coefficient_spread":null,"wall_seconds":7.998023921},"status":"Reused"},{"case":"sideslip-m2.000-a+15.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":176,"mesh_cells":113092,"mesh_nodes":22152,"residual_drop":1.8752792920037369,"unconverged_coefficient_spread":null,"wall_seconds":15.482268544},"status":"Reused"},{"case":"bodyflap-m2.000-a+15.00-b+0.00-body_flap-20.00","stats":{"friction_nonfinite_triangles":0,"iterations":251,"mesh_cells":55769,"mesh_nodes":11871,"residual_drop":1.991257325192304,"unconverged_coefficient_spread":null,"wall_seconds":7.878535509},"status":"Reused"},{"case":"elevon-m2.000-a+15.00-b+0.00-elevon_left-27.50","stats":{"friction_nonfinite_triangles":0,"iterations":168,"mesh_cells":111231,"mesh_nodes":21851,"residual_drop":1.9432603344501935,"unconverged_coefficient_spread":null,"wall_seconds":36.089743963},"status":"Reused"},{"case":"elevon-m2.000-a+15.00-b+0.00-elevon_left-16.00","stats":{"friction_nonfinite_triangles":0,"iterations":162,"mesh_cells":112694,"mesh_nodes":22081,"residual_drop":1.9922372342614487,"unconverged_coefficient_spread":null,"wall_seconds":43.300088931},"status":"Reused"},{"case":"elevon-m2.000-a+15.00-b+0.00-elevon_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":162,"mesh_cells":110849,"mesh_nodes":21776,"residual_drop":2.009014355618253,"unconverged_coefficient_spread":null,"wall_seconds":41.592811149},"status":"Reused"},{"case":"rudder-m2.000-a+15.00-b+0.00-rudder_left+5.00","stats":{"friction_nonfinite_triangles":0,"iterations":1000,"mesh_cells":112275,"mesh_nodes":22018,"residual_drop":1.3680416027215485,"unconverged_coefficient_spread":0.0004905136725310566,"wall_seconds":71.943576121},"status":"Reused"},{"case":"machstep-m1.950-a+15.00-b+0.00","stats":{"friction_nonfinite_triangles":0,"iterations":251,"mesh_cells":52422,"mesh_nodes":11332,"residual_drop":2.118834976128519,"unconverged_coefficient_spread":null,"wall_seconds":6.66122461},"status":"Reused"},{"case":"machstep-m1.950-a+15.00-b+2.00","stats":{"friction_nonfinite_triangles":0,"iterations":162,"mesh_cells":116379,"mesh_nodes":22693,"residual_drop":2.0754056682083872,"unconverged_coefficient_spread":null,"wall_seconds":12.082539452},"status":"Reused"}],"level":"coarse"},"plan":"# The thesis's simulation plan for HORUS-2B (Annega, Table 5.1, nominal\n# conditions of Table 7.1, altitude variation of Table 7.2), made rectilinear\n# for the coefficient table: sideslip cases are run at every angle of attack\n# (the thesis ran them at alpha = 10 deg only) and -beta follows from the\n# vehicle's mirror symmetry.\nname = \"horus-2b-thesis\"\n\n[vehicle]\ngeometry = \"builtin:horus-2b\"\n# horus-2b.md, entry configuration.\nmass = 26029.2\nixx = 119180.0\niyy = 769210.0\nizz = 805450.0\n# Mesh frame (x aft of the nose tip, y right, z up), m. Thesis 7.3.3: 61 % of\n# 23 m (14.03 m) and 56 % of 25 m (14.0 m) behind the nose.\ncenters_of_mass = [[14.0, 0.0, 0.0], [14.03, 0.0, 0.0]]\n\n[reference]\ns_ref = 110.0\nb_ref = 13.0\nc_ref = 23.0\nmoment_reference = [14.0, 0.0, 0.0]\n\n# Table 7.1; US76 supplies the free stream. Trim elevons from thesis Table 5.1.\n[[conditions]]\nmach = 0.8\naltitude = 5000.0\nelevon_trim_deg = -16.0\n\n[[conditions]]\nmach = 1.2\naltitude = 12000.0\nelevon_trim_deg = -27.5\n\n[[conditions]]\nmach = 2.0\naltitude = 20000.0\nextra_altitudes = [19000.0]\nelevon_trim_deg = -16.0\n\n[sweep]\nalpha_deg = [5.0, 10.0, 15.0]\nalpha_reference_deg = 10.0\nbeta_deg = [0.0, 2.0]\nbody_flap_deg = [0.0, -20.0]\nelevon_deg = [0.0, 5.0]\nrudder_deg = [0.0, 5.0]\n# Backward Mach step for the Mach derivatives (thesis 5.6: 0.05).\nmach_step = 0.05\n\n[mesh]\nlevel = \"coarse\"\n\n# Thesis Table 7.1: adiabatic wall (T_aw).\n[boundary_layer]\nwall_temperature = { model = \"adiabatic\" }\n\n# Engineering convergence for the sweep: 3 orders of residual drop, or\n# C_L, C_D and C_m steady to 1e-4 over 50 iterations (1 % of the C_m change\n# over the 5 deg alpha step), at most 1000 iterations.\n[solver.convergence]\nresidual_drop_orders = 3.0\ncoefficient_window = 50\ncoefficient_tolerance = 1e-4\nmin_iterations = 100\nmax_iterations = 1000\n","run_time_s":60.920381133,"solver_settings":{"boundary_layer":{"attachment_lines":{"enabled":true,"max_anisotropy":0.5,"min_convergence":0.5,"stagnation_exclusion_epsilons":3.0},"epsilon_edge_lengths":3.0,"epsilon_m":null,"laminar_friction":"blasius_eckert","max_steps":20000,"metric":"hamilton","prandtl":0.71,"stagnation":"auto","stagnation_speed_fraction":0.05,"step_fraction":0.5,"sutherland_b":1.458e-6,"sutherland_s_k":110.4,"transition":{"model":"wazzan","shape_factor":2.5916},"turbulent_friction":"van_driest_i_i","turbulent_max_iterations":100,"turbulent_n_floor":4.0,"turbulent_n_table":null,"turbulent_tolerance":1e-7,"wall_temperature":{"model":"adiabatic"}},"case":{"alpha_deg":0.0,"altitudes":[],"beta_deg":0.0,"condition":0,"deflections_deg":{},"mach":0.0,"purpose":"clean","symmetry":"half"},"euler":{"cfl":{"backoff":0.3,"growth":1.15,"initial":2.0,"max":200.0,"min":0.05},"convergence":{"coefficient_tolerance":0.0001,"coefficient_window":50,"max_iterations":1000,"min_iterations":100,"residual_drop_orders":3.0},"first_order_drop_orders":2.0,"first_order_iterations":100,"flux":{"entropy_fix":0.1,"kind":"roe"},"freeze_limiter_drop_orders":3.0,"limiter":{"k":0.05,"kind":"venkatakrishnan"},"max_relative_change":0.2,"reference":{"area":110.0,"lateral_length":13.0,"moment_point":[14.0,0.0,0.0],"pitch_length":23.0},"second_order":true,"threads":null,"time":{"dissipation_factor":1.2,"kind":"implicit","sweeps":4}},"geometry":"builtin:horus-2b","level":"coarse","version":"aero-host 0.1.0 chain 1"}},"table":{"b_ref_m":13.0,"c_ref_m":23.0,"created":"2026-12-13","generator":"aero-host 0.1.0 chain 1","input_hash":"de48add5396324385c27686f943529778cb6c746d284a5f55c3e86f017e0e0aa","moment_reference_m":[14.0,0.0,0.0],"note":"plan horus-2b-thesis; 81 cases, 0 failed","s_ref_m2":110.0}}
-->
<aerodynamics>
  <function name="aero/coefficient/CD_clean">
    <description>C_D clean configuration, clean grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">aero/beta-deg</independentVar>
      <tableData breakPoint="-2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.111483894 0.11417817 0.13916986 0.13297163 0.08061566 0.077330574
        10 0.15154028 0.15637867 0.18379983 0.17607507 0.11159017 0.10774358
        14.999999999999998 0.2179996 0.22289464 0.26044223 0.25235385 0.17062068 0.16579944
      </tableData>
      <tableData breakPoint="0">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.106591895 0.10905989 0.13140494 0.12385913 0.07866229 0.077677414
        10 0.14725871 0.15151252 0.17633653 0.1681619 0.10946494 0.10844184
        14.999999999999998 0.21470419 0.21893375 0.25315768 0.24564235 0.16850328 0.16704153
      </tableData>
      <tableData breakPoint="2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.111483894 0.11417817 0.13916986 0.13297163 0.08061566 0.077330574
        10 0.15154028 0.15637867 0.18379983 0.17607507 0.11159017 0.10774358
        14.999999999999998 0.2179996 0.22289464 0.26044223 0.25235385 0.17062068 0.16579944
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CL_clean">
    <description>C_L clean configuration, clean grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">aero/beta-deg</independentVar>
      <tableData breakPoint="-2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.1901449 0.1987691 0.15668622 0.1522822 0.11399343 0.11142356
        10 0.37792206 0.38919377 0.36311805 0.35427722 0.25539497 0.251046
        14.999999999999998 0.5479964 0.5603676 0.55548465 0.54705125 0.40667635 0.40021002
      </tableData>
      <tableData breakPoint="0">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.194596 0.20359184 0.15923303 0.15220745 0.11250549 0.11187932
        10 0.3848881 0.39571282 0.36725712 0.35683298 0.2533689 0.2510585
        14.999999999999998 0.55712426 0.5680057 0.55891097 0.5508636 0.40424925 0.39923707
      </tableData>
      <tableData breakPoint="2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.1901449 0.1987691 0.15668622 0.1522822 0.11399343 0.11142356
        10 0.37792206 0.38919377 0.36311805 0.35427722 0.25539497 0.251046
        14.999999999999998 0.5479964 0.5603676 0.55548465 0.54705125 0.40667635 0.40021002
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CS_clean">
    <description>C_S clean configuration, clean grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">aero/beta-deg</independentVar>
      <tableData breakPoint="-2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.018737318 0.021260994 0.015995678 0.014256382 0.0132324165 0.011694713
        10 0.015510884 0.015943667 0.011002043 0.008604313 0.011235147 0.010198891
        14.999999999999998 0.01095696 0.009705981 0.0034616638 0.0018996672 0.009297801 0.008093306
      </tableData>
      <tableData breakPoint="0">
               0.75 0.8 1.15 1.2 1.95 2
        5 0 0 0 0 0 0
        10 0 0 0 0 0 0
        14.999999999999998 0 0 0 0 0 0
      </tableData>
      <tableData breakPoint="2">
               0.75 0.8 1.15 1.2 1.95 2
        5 -0.018737318 -0.021260994 -0.015995678 -0.014256382 -0.0132324165 -0.011694713
        10 -0.015510884 -0.015943667 -0.011002043 -0.008604313 -0.011235147 -0.010198891
        14.999999999999998 -0.01095696 -0.009705981 -0.0034616638 -0.0018996672 -0.009297801 -0.008093306
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cl_clean">
    <description>C_l clean configuration, clean grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">aero/beta-deg</independentVar>
      <tableData breakPoint="-2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.0050435322 0.005511153 0.0014804115 0.0010158572 0.0001841134 -0.00014153327
        10 0.006496336 0.006369789 0.0035187216 0.0027556142 0.0014353716 0.0011126909
        14.999999999999998 0.008140793 0.0072177183 0.0049608587 0.004822052 0.0025782392 0.0021670477
      </tableData>
      <tableData breakPoint="0">
               0.75 0.8 1.15 1.2 1.95 2
        5 0 0 0 0 0 0
        10 0 0 0 0 0 0
        14.999999999999998 0 0 0 0 0 0
      </tableData>
      <tableData breakPoint="2">
               0.75 0.8 1.15 1.2 1.95 2
        5 -0.0050435322 -0.005511153 -0.0014804115 -0.0010158572 -0.0001841134 0.00014153327
        10 -0.006496336 -0.006369789 -0.0035187216 -0.0027556142 -0.0014353716 -0.0011126909
        14.999999999999998 -0.008140793 -0.0072177183 -0.0049608587 -0.004822052 -0.0025782392 -0.0021670477
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cm_clean">
    <description>C_m clean configuration, clean grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">aero/beta-deg</independentVar>
      <tableData breakPoint="-2">
               0.75 0.8 1.15 1.2 1.95 2
        5 -0.040596366 -0.045086093 -0.031738453 -0.030178865 -0.01682533 -0.016087722
        10 -0.071248494 -0.076663755 -0.07400634 -0.071523406 -0.03379185 -0.03246018
        14.999999999999998 -0.09324241 -0.09845805 -0.106725276 -0.1043738 -0.048008144 -0.0463395
      </tableData>
      <tableData breakPoint="0">
               0.75 0.8 1.15 1.2 1.95 2
        5 -0.043004025 -0.04743819 -0.032860007 -0.030356443 -0.01607354 -0.015997943
        10 -0.07451523 -0.0798422 -0.07548343 -0.07221518 -0.033119872 -0.03227368
        14.999999999999998 -0.09770103 -0.10236607 -0.10786135 -0.105075195 -0.04774808 -0.04593225
      </tableData>
      <tableData breakPoint="2">
               0.75 0.8 1.15 1.2 1.95 2
        5 -0.040596366 -0.045086093 -0.031738453 -0.030178865 -0.01682533 -0.016087722
        10 -0.071248494 -0.076663755 -0.07400634 -0.071523406 -0.03379185 -0.03246018
        14.999999999999998 -0.09324241 -0.09845805 -0.106725276 -0.1043738 -0.048008144 -0.0463395
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cn_clean">
    <description>C_n clean configuration, clean grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">aero/beta-deg</independentVar>
      <tableData breakPoint="-2">
               0.75 0.8 1.15 1.2 1.95 2
        5 -0.0064662797 -0.008901214 -0.003974154 -0.002981036 0.00089838053 0.00208369
        10 -0.00565357 -0.006324117 -0.0020015284 -0.0004378964 0.002257357 0.0030329176
        14.999999999999998 -0.004756661 -0.004056676 0.0009694197 0.0017817811 0.0032686547 0.0038831048
      </tableData>
      <tableData breakPoint="0">
               0.75 0.8 1.15 1.2 1.95 2
        5 0 0 0 0 0 0
        10 0 0 0 0 0 0
        14.999999999999998 0 0 0 0 0 0
      </tableData>
      <tableData breakPoint="2">
               0.75 0.8 1.15 1.2 1.95 2
        5 0.0064662797 0.008901214 0.003974154 0.002981036 -0.00089838053 -0.00208369
        10 0.00565357 0.006324117 0.0020015284 0.0004378964 -0.002257357 -0.0030329176
        14.999999999999998 0.004756661 0.004056676 -0.0009694197 -0.0017817811 -0.0032686547 -0.0038831048
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CD_body_flap">
    <description>C_D increment, body_flap grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/bodyflap-pos-deg</independentVar>
      <tableData breakPoint="-20">
               0.8 1.2 2
        5 -0.02284835 -0.004660373 0.00048173522
        10 -0.037438404 -0.013713348 -0.0023820444
        14.999999999999998 -0.051843975 -0.02303226 -0.005751874
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CL_body_flap">
    <description>C_L increment, body_flap grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/bodyflap-pos-deg</independentVar>
      <tableData breakPoint="-20">
               0.8 1.2 2
        5 -0.16511825 -0.06091754 -0.024178106
        10 -0.15972269 -0.07302936 -0.027838394
        14.999999999999998 -0.15228651 -0.078662015 -0.03074248
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CS_body_flap">
    <description>C_S increment, body_flap grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/bodyflap-pos-deg</independentVar>
      <tableData breakPoint="-20">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cl_body_flap">
    <description>C_l increment, body_flap grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/bodyflap-pos-deg</independentVar>
      <tableData breakPoint="-20">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cm_body_flap">
    <description>C_m increment, body_flap grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/bodyflap-pos-deg</independentVar>
      <tableData breakPoint="-20">
               0.8 1.2 2
        5 0.062689446 0.02647347 0.010251768
        10 0.061467413 0.031942457 0.011585249
        14.999999999999998 0.059914865 0.03460386 0.013213809
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cn_body_flap">
    <description>C_n increment, body_flap grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/bodyflap-pos-deg</independentVar>
      <tableData breakPoint="-20">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CD_elevon_left">
    <description>C_D increment, elevon_left grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/left-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.024533264 0.021665398 0.0072217174
        10 0.002156166 0.0067301374 0.0015476579
        14.999999999999998 -0.017105293 -0.006771212 -0.0043174354
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.0034667067 0.013350244 0.0006731079
        10 -0.009643784 0.0042157196 -0.0026138332
        14.999999999999998 -0.02006656 -0.0052503482 -0.0054448815
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.0155078955 0.012645429 -0.00017480235
        10 0.018246615 0.013849127 0.0004888228
        14.999999999999998 0.017985983 0.014452628 0.0012097406
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CL_elevon_left">
    <description>C_L increment, elevon_left grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/left-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 -0.23113522 -0.10769701 -0.041304834
        10 -0.22895372 -0.10249102 -0.03470394
        14.999999999999998 -0.2088737 -0.091930866 -0.028162152
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 -0.14510502 -0.06578043 -0.019326298
        10 -0.14078742 -0.06293253 -0.017173246
        14.999999999999998 -0.12656873 -0.058385033 -0.015036495
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.037070453 0.020972233 0.0059849136
        10 0.03030625 0.017070279 0.006117008
        14.999999999999998 0.024251776 0.013996817 0.007208703
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CS_elevon_left">
    <description>C_S increment, elevon_left grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/left-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 -0.023225114 -0.010864572 0.0026493163
        10 -0.023139888 -0.0063306387 0.0007437536
        14.999999999999998 -0.014423932 -0.0030911104 -0.000663597
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 -0.024035662 -0.0047949404 0.0010476335
        10 -0.02324126 -0.0012398028 0.00038840322
        14.999999999999998 -0.013624306 -0.0033569506 -0.00020650552
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.0054425336 -0.0000986273 -0.0017101888
        10 0.0047724796 0.0004288747 -0.0018237627
        14.999999999999998 0.0049905553 -0.00056394987 -0.0017004753
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cl_elevon_left">
    <description>C_l increment, elevon_left grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/left-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 -0.05178551 -0.032584235 -0.011713809
        10 -0.051429894 -0.029734932 -0.009737943
        14.999999999999998 -0.047032174 -0.025612196 -0.008341002
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 -0.034664642 -0.020073429 -0.0053515392
        10 -0.033298984 -0.017769294 -0.0048425654
        14.999999999999998 -0.028354453 -0.015825192 -0.0048178798
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.011779089 0.0052741817 0.0014629243
        10 0.010760003 0.0050779562 0.0016058548
        14.999999999999998 0.008560245 0.00442813 0.0016677914
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cm_elevon_left">
    <description>C_m increment, elevon_left grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/left-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.087996125 0.04447431 0.016718108
        10 0.0866464 0.042517174 0.014380595
        14.999999999999998 0.078994565 0.03838179 0.012116759
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.05619627 0.028334636 0.008192425
        10 0.05472689 0.026952796 0.0073066056
        14.999999999999998 0.049473193 0.024827288 0.0068485024
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.014908149 -0.009310272 -0.0030629665
        10 -0.012577966 -0.008263774 -0.003320434
        14.999999999999998 -0.009715381 -0.007663186 -0.0036500893
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cn_elevon_left">
    <description>C_n increment, elevon_left grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/left-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.009812271 0.0028884246 -0.005674064
        10 0.010918201 0.0014536646 -0.0027333482
        14.999999999999998 0.005548761 0.00073579967 -0.00014120784
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.016818244 0.0020068898 -0.0015100811
        10 0.017336907 0.000063253574 -0.00041828537
        14.999999999999998 0.010930929 0.0025093686 0.00060277624
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.005930352 -0.0008866547 0.0008971001
        10 -0.0053070732 -0.0017117311 0.0006818886
        14.999999999999998 -0.0044391826 -0.0014947362 0.00031885848
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CD_elevon_right">
    <description>C_D increment, elevon_right grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/right-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.024533264 0.021665398 0.0072217174
        10 0.002156166 0.0067301374 0.0015476579
        14.999999999999998 -0.017105293 -0.006771212 -0.0043174354
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.0034667067 0.013350244 0.0006731079
        10 -0.009643784 0.0042157196 -0.0026138332
        14.999999999999998 -0.02006656 -0.0052503482 -0.0054448815
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.0155078955 0.012645429 -0.00017480235
        10 0.018246615 0.013849127 0.0004888228
        14.999999999999998 0.017985983 0.014452628 0.0012097406
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CL_elevon_right">
    <description>C_L increment, elevon_right grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/right-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 -0.23113522 -0.10769701 -0.041304834
        10 -0.22895372 -0.10249102 -0.03470394
        14.999999999999998 -0.2088737 -0.091930866 -0.028162152
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 -0.14510502 -0.06578043 -0.019326298
        10 -0.14078742 -0.06293253 -0.017173246
        14.999999999999998 -0.12656873 -0.058385033 -0.015036495
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.037070453 0.020972233 0.0059849136
        10 0.03030625 0.017070279 0.006117008
        14.999999999999998 0.024251776 0.013996817 0.007208703
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CS_elevon_right">
    <description>C_S increment, elevon_right grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/right-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.023225114 0.010864572 -0.0026493163
        10 0.023139888 0.0063306387 -0.0007437536
        14.999999999999998 0.014423932 0.0030911104 0.000663597
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.024035662 0.0047949404 -0.0010476335
        10 0.02324126 0.0012398028 -0.00038840322
        14.999999999999998 0.013624306 0.0033569506 0.00020650552
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 -0 -0 -0
        10 -0 -0 -0
        14.999999999999998 -0 -0 -0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.0054425336 0.0000986273 0.0017101888
        10 -0.0047724796 -0.0004288747 0.0018237627
        14.999999999999998 -0.0049905553 0.00056394987 0.0017004753
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cl_elevon_right">
    <description>C_l increment, elevon_right grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/right-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.05178551 0.032584235 0.011713809
        10 0.051429894 0.029734932 0.009737943
        14.999999999999998 0.047032174 0.025612196 0.008341002
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.034664642 0.020073429 0.0053515392
        10 0.033298984 0.017769294 0.0048425654
        14.999999999999998 0.028354453 0.015825192 0.0048178798
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 -0 -0 -0
        10 -0 -0 -0
        14.999999999999998 -0 -0 -0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.011779089 -0.0052741817 -0.0014629243
        10 -0.010760003 -0.0050779562 -0.0016058548
        14.999999999999998 -0.008560245 -0.00442813 -0.0016677914
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cm_elevon_right">
    <description>C_m increment, elevon_right grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/right-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 0.087996125 0.04447431 0.016718108
        10 0.0866464 0.042517174 0.014380595
        14.999999999999998 0.078994565 0.03838179 0.012116759
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 0.05619627 0.028334636 0.008192425
        10 0.05472689 0.026952796 0.0073066056
        14.999999999999998 0.049473193 0.024827288 0.0068485024
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.014908149 -0.009310272 -0.0030629665
        10 -0.012577966 -0.008263774 -0.003320434
        14.999999999999998 -0.009715381 -0.007663186 -0.0036500893
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cn_elevon_right">
    <description>C_n increment, elevon_right grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/right-elevon-pos-deg</independentVar>
      <tableData breakPoint="-27.5">
               0.8 1.2 2
        5 -0.009812271 -0.0028884246 0.005674064
        10 -0.010918201 -0.0014536646 0.0027333482
        14.999999999999998 -0.005548761 -0.00073579967 0.00014120784
      </tableData>
      <tableData breakPoint="-16">
               0.8 1.2 2
        5 -0.016818244 -0.0020068898 0.0015100811
        10 -0.017336907 -0.000063253574 0.00041828537
        14.999999999999998 -0.010930929 -0.0025093686 -0.00060277624
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 -0 -0 -0
        10 -0 -0 -0
        14.999999999999998 -0 -0 -0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.005930352 0.0008866547 -0.0008971001
        10 0.0053070732 0.0017117311 -0.0006818886
        14.999999999999998 0.0044391826 0.0014947362 -0.00031885848
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CD_rudder">
    <description>C_D increment, rudder grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
      <tableData breakPoint="-5">
               0.8 1.2 2
        5 0.0076502543 0.010533323 0.0009552491
        10 0.007814472 0.009963988 0.0011933298
        14.999999999999998 0.005307017 0.008196648 0.0023028199
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.0076502543 0.010533323 0.0009552491
        10 0.007814472 0.009963988 0.0011933298
        14.999999999999998 0.005307017 0.008196648 0.0023028199
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CL_rudder">
    <description>C_L increment, rudder grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
      <tableData breakPoint="-5">
               0.8 1.2 2
        5 -0.0017101901 0.0016647137 -0.00000045631265
        10 -0.0051843207 -0.0016621749 -0.000009612081
        14.999999999999998 -0.008301726 -0.0039799707 -0.000388276
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.0017101901 0.0016647137 -0.00000045631265
        10 -0.0051843207 -0.0016621749 -0.000009612081
        14.999999999999998 -0.008301726 -0.0039799707 -0.000388276
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/CS_rudder">
    <description>C_S increment, rudder grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
      <tableData breakPoint="-5">
               0.8 1.2 2
        5 -0.011200243 -0.0032422615 -0.0015045027
        10 -0.008485535 -0.0029194867 -0.0011241571
        14.999999999999998 -0.005324127 -0.0029971285 -0.0007830702
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.011200243 0.0032422615 0.0015045027
        10 0.008485535 0.0029194867 0.0011241571
        14.999999999999998 0.005324127 0.0029971285 0.0007830702
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cl_rudder">
    <description>C_l increment, rudder grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
      <tableData breakPoint="-5">
               0.8 1.2 2
        5 -0.003545227 -0.00019996738 -0.00026510214
        10 -0.0026549418 -0.00068994955 -0.00022585102
        14.999999999999998 -0.0015090853 -0.0012348095 -0.00024365172
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.003545227 0.00019996738 0.00026510214
        10 0.0026549418 0.00068994955 0.00022585102
        14.999999999999998 0.0015090853 0.0012348095 0.00024365172
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cm_rudder">
    <description>C_m increment, rudder grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
      <tableData breakPoint="-5">
               0.8 1.2 2
        5 0.00070991315 -0.00071877247 -0.00028715027
        10 0.0020617237 0.00016316959 -0.00042095387
        14.999999999999998 0.0038817541 -0.00004792958 -0.0002941497
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 0.00070991315 -0.00071877247 -0.00028715027
        10 0.0020617237 0.00016316959 -0.00042095387
        14.999999999999998 0.0038817541 -0.00004792958 -0.0002941497
      </tableData>
    </table>
  </function>
  <function name="aero/coefficient/Cn_rudder">
    <description>C_n increment, rudder grid</description>
    <table>
      <independentVar lookup="row">aero/alpha-deg</independentVar>
      <independentVar lookup="column">velocities/mach</independentVar>
      <independentVar lookup="table">fcs/rudder-pos-deg</independentVar>
      <tableData breakPoint="-5">
               0.8 1.2 2
        5 0.009359659 0.0034357938 0.0015105044
        10 0.0069142906 0.0034395736 0.0012909116
        14.999999999999998 0.00413346 0.003964769 0.0009798704
      </tableData>
      <tableData breakPoint="0">
               0.8 1.2 2
        5 0 0 0
        10 0 0 0
        14.999999999999998 0 0 0
      </tableData>
      <tableData breakPoint="5">
               0.8 1.2 2
        5 -0.009359659 -0.0034357938 -0.0015105044
        10 -0.0069142906 -0.0034395736 -0.0012909116
        14.999999999999998 -0.00413346 -0.003964769 -0.0009798704
      </tableData>
    </table>
  </function>
</aerodynamics>
