<mujoco model="cmu_salsa_60_01">
  <compiler angle="radian" boundmass="1e-5" boundinertia="1e-9" autolimits="true" />
  <option timestep="0.005" gravity="0 0 -9.81" />
  <size memory="8M" />
  <custom>
    <text name="hhtsim.humanoid" data="{&quot;format&quot;:&quot;hhtsim.humanoid&quot;,&quot;version&quot;:1,&quot;skeleton&quot;:{&quot;joint_names&quot;:[&quot;hip&quot;,&quot;abdomen&quot;,&quot;chest&quot;,&quot;neck&quot;,&quot;head&quot;,&quot;leftEye&quot;,&quot;rightEye&quot;,&quot;rCollar&quot;,&quot;rShldr&quot;,&quot;rForeArm&quot;,&quot;rHand&quot;,&quot;rThumb1&quot;,&quot;rThumb2&quot;,&quot;rIndex1&quot;,&quot;rIndex2&quot;,&quot;rMid1&quot;,&quot;rMid2&quot;,&quot;rRing1&quot;,&quot;rRing2&quot;,&quot;rPinky1&quot;,&quot;rPinky2&quot;,&quot;lCollar&quot;,&quot;lShldr&quot;,&quot;lForeArm&quot;,&quot;lHand&quot;,&quot;lThumb1&quot;,&quot;lThumb2&quot;,&quot;lIndex1&quot;,&quot;lIndex2&quot;,&quot;lMid1&quot;,&quot;lMid2&quot;,&quot;lRing1&quot;,&quot;lRing2&quot;,&quot;lPinky1&quot;,&quot;lPinky2&quot;,&quot;rButtock&quot;,&quot;rThigh&quot;,&quot;rShin&quot;,&quot;rFoot&quot;,&quot;lButtock&quot;,&quot;lThigh&quot;,&quot;lShin&quot;,&quot;lFoot&quot;],&quot;parents&quot;:[-1,0,1,2,3,4,4,2,7,8,9,10,11,10,13,10,15,10,17,10,19,2,21,22,23,24,25,24,27,24,29,24,31,24,33,0,35,36,37,0,39,40,41],&quot;offsets&quot;:[[0.0,0.0,0.0],[0.0,0.161626,-0.005715],[0.0,0.09144,-0.00381],[0.0,0.173355,-0.017145],[-0.001905,0.055245,0.009525],[0.032385,0.062865,0.062865],[-0.028575,0.062865,0.062865],[-0.020955,0.150495,-0.0381],[-0.06858,-0.01524,0.01143],[-0.220111,-0.013371,0.00381],[-0.176468,0.006041,0.055245],[-0.009525,-0.003812,0.02667],[-0.026331,-0.004098,0.02667],[-0.060621,0.00733,0.043815],[-0.019848,-0.006908,0.01223],[-0.064431,0.009235,0.02667],[-0.024232,-0.00461,0.008318],[-0.06897,0.004271,0.01185],[-0.020385,-0.006405,-0.000155],[-0.064625,-0.000373,-0.003581],[-0.014276,-0.005058,-0.005476],[0.020955,0.150495,-0.0381],[0.06858,-0.01524,0.01143],[0.220111,-0.013371,0.00381],[0.176468,0.006041,0.055245],[0.009525,-0.003812,0.02667],[0.026331,-0.004098,0.02667],[0.060621,0.00733,0.043815],[0.019848,-0.006908,0.01223],[0.064431,0.009235,0.02667],[0.024232,-0.00461,0.008318],[0.06897,0.004271,0.01185],[0.020385,-0.006405,-0.000155],[0.064625,-0.000373,-0.003581],[0.014276,-0.005058,-0.005476],[-0.06858,0.033991,0.009525],[0.0,-0.013335,-0.017145],[0.0,-0.287655,0.005715],[0.005715,-0.352425,-0.040005],[0.06858,0.033991,0.009525],[0.0,-0.013335,-0.017145],[0.0,-0.287655,0.005715],[-0.005715,-0.352425,-0.040005]],&quot;channels&quot;:[[&quot;Xposition&quot;,&quot;Yposition&quot;,&quot;Zposition&quot;,&quot;Zrotation&quot;,&quot;Yrotation&quot;,&quot;Xrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;]],&quot;end_site_parents&quot;:[5,6,12,14,16,18,20,26,28,30,32,34,38,42],&quot;end_site_offsets&quot;:[[0.007812,0.0,0.0],[0.007812,0.0,0.0],[-0.013927,-0.009235,0.011176],[-0.012697,-0.001834,0.009102],[-0.019418,-0.00257,0.006542],[-0.018269,-0.002297,0.001313],[-0.013221,-0.004044,-0.004744],[0.013927,-0.009235,0.011176],[0.012697,-0.001834,0.009102],[0.019418,-0.00257,0.006542],[0.018269,-0.002297,0.001313],[0.013221,-0.004044,-0.004744],[-0.008766,-0.028903,0.094555],[0.008766,-0.028903,0.094555]],&quot;position_replaces_offset&quot;:[false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false],&quot;length_unit_m&quot;:1.4896524680798993,&quot;up_axis&quot;:&quot;Y&quot;},&quot;joint_bodies&quot;:[&quot;hip&quot;,&quot;abdomen&quot;,&quot;chest&quot;,&quot;neck&quot;,&quot;head&quot;,&quot;leftEye&quot;,&quot;rightEye&quot;,&quot;rCollar&quot;,&quot;rShldr&quot;,&quot;rForeArm&quot;,&quot;rHand&quot;,&quot;rThumb1&quot;,&quot;rThumb2&quot;,&quot;rIndex1&quot;,&quot;rIndex2&quot;,&quot;rMid1&quot;,&quot;rMid2&quot;,&quot;rRing1&quot;,&quot;rRing2&quot;,&quot;rPinky1&quot;,&quot;rPinky2&quot;,&quot;lCollar&quot;,&quot;lShldr&quot;,&quot;lForeArm&quot;,&quot;lHand&quot;,&quot;lThumb1&quot;,&quot;lThumb2&quot;,&quot;lIndex1&quot;,&quot;lIndex2&quot;,&quot;lMid1&quot;,&quot;lMid2&quot;,&quot;lRing1&quot;,&quot;lRing2&quot;,&quot;lPinky1&quot;,&quot;lPinky2&quot;,&quot;rButtock&quot;,&quot;rThigh&quot;,&quot;rShin&quot;,&quot;rFoot&quot;,&quot;lButtock&quot;,&quot;lThigh&quot;,&quot;lShin&quot;,&quot;lFoot&quot;],&quot;foot_geoms&quot;:{&quot;left&quot;:[&quot;lFoot:foot&quot;],&quot;right&quot;:[&quot;rFoot:foot&quot;]},&quot;geom_parts&quot;:{&quot;floor&quot;:&quot;floor&quot;,&quot;hip&gt;abdomen&quot;:&quot;torso&quot;,&quot;hip&gt;rButtock&quot;:&quot;torso&quot;,&quot;hip&gt;lButtock&quot;:&quot;torso&quot;,&quot;abdomen&gt;chest&quot;:&quot;torso&quot;,&quot;chest&gt;neck&quot;:&quot;torso&quot;,&quot;chest&gt;rCollar&quot;:&quot;torso&quot;,&quot;chest&gt;lCollar&quot;:&quot;torso&quot;,&quot;neck&gt;head&quot;:&quot;head&quot;,&quot;rCollar&gt;rShldr&quot;:&quot;right_arm&quot;,&quot;rShldr&gt;rForeArm&quot;:&quot;right_arm&quot;,&quot;rForeArm&gt;rHand&quot;:&quot;right_arm&quot;,&quot;lCollar&gt;lShldr&quot;:&quot;left_arm&quot;,&quot;lShldr&gt;lForeArm&quot;:&quot;left_arm&quot;,&quot;lForeArm&gt;lHand&quot;:&quot;left_arm&quot;,&quot;rButtock&gt;rThigh&quot;:&quot;torso&quot;,&quot;rThigh&gt;rShin&quot;:&quot;right_leg&quot;,&quot;rShin&gt;rFoot&quot;:&quot;right_leg&quot;,&quot;lButtock&gt;lThigh&quot;:&quot;torso&quot;,&quot;lThigh&gt;lShin&quot;:&quot;left_leg&quot;,&quot;lShin&gt;lFoot&quot;:&quot;left_leg&quot;,&quot;head:head&quot;:&quot;head&quot;,&quot;lHand:hand&quot;:&quot;left_hand&quot;,&quot;rHand:hand&quot;:&quot;right_hand&quot;,&quot;lFoot:foot&quot;:&quot;left_foot&quot;,&quot;rFoot:foot&quot;:&quot;right_foot&quot;},&quot;height_m&quot;:1.6991122494913975,&quot;build&quot;:{&quot;reference&quot;:&quot;cmu/60_01_scaled.bvh&quot;,&quot;reference_frames&quot;:2241,&quot;rest_pose&quot;:{&quot;pose&quot;:&quot;zero pose (BVH OFFSETs)&quot;},&quot;zero_pose_upright&quot;:true,&quot;feet_fitted&quot;:{&quot;left&quot;:true,&quot;right&quot;:true},&quot;foot_planted_frames&quot;:{&quot;left&quot;:{&quot;heel&quot;:429,&quot;tip&quot;:454},&quot;right&quot;:{&quot;heel&quot;:400,&quot;tip&quot;:495}},&quot;density_kg_m3&quot;:1000.0,&quot;n_excludes&quot;:23,&quot;n_rest_touching&quot;:6},&quot;mass_kg&quot;:68.12599650746232}" />
  </custom>
  <default>
    <geom density="1000.0" contype="1" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" rgba="0.75 0.72 0.68 1" />
    <joint damping="0" armature="0" limited="false" />
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="256" height="256" rgb1="0.32 0.34 0.38" rgb2="0.42 0.44 0.48" />
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0" />
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0 -1" directional="true" />
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" rgba="1 1 1 1" />
    <body name="hip" pos="0 0 0" quat="0.7071067811865475 0.7071067811865475 0 0">
      <freejoint name="hip:free" />
      <geom name="hip&gt;abdomen" type="capsule" size="0.08155738797558708" fromto="0 0 0 0 0.2407665698058818 -0.008513363855076624" />
      <geom name="hip&gt;rButtock" type="capsule" size="0.07646005122711289" fromto="0 0 0 -0.1021603662609195 0.050634777042503853 0.014188939758461042" />
      <geom name="hip&gt;lButtock" type="capsule" size="0.07646005122711289" fromto="0 0 0 0.1021603662609195 0.050634777042503853 0.014188939758461042" />
      <body name="abdomen" pos="0 0.2407665698058818 -0.008513363855076624">
        <joint name="abdomen:Zrotation" type="hinge" axis="0 0 1.0" />
        <joint name="abdomen:Xrotation" type="hinge" axis="1.0 0 0" />
        <joint name="abdomen:Yrotation" type="hinge" axis="0 1.0 0" />
        <geom name="abdomen&gt;chest" type="capsule" size="0.08155738797558708" fromto="0 0 0 0 0.13621382168122598 -0.005675575903384416" />
        <body name="chest" pos="0 0.13621382168122598 -0.005675575903384416">
          <joint name="chest:Zrotation" type="hinge" axis="0 0 1.0" />
          <joint name="chest:Xrotation" type="hinge" axis="1.0 0 0" />
          <joint name="chest:Yrotation" type="hinge" axis="0 1.0 0" />
          <geom name="chest&gt;neck" type="capsule" size="0.08155738797558708" fromto="0 0 0 0 0.2582387036039909 -0.025540091565229874" />
          <geom name="chest&gt;rCollar" type="capsule" size="0.04757514298575913" fromto="-0.003182036877517829 0.022852810302173496 -0.005785521595486962 -0.028033630591096464 0.20133243788151095 -0.050970237438357206" />
          <geom name="chest&gt;lCollar" type="capsule" size="0.04757514298575913" fromto="0.003182036877517829 0.022852810302173496 -0.005785521595486962 0.028033630591096464 0.20133243788151095 -0.050970237438357206" />
          <body name="neck" pos="0 0.2582387036039909 -0.025540091565229874">
            <joint name="neck:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="neck:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="neck:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="neck&gt;head" type="capsule" size="0.04417691848677633" fromto="-0.0007501634053031903 0.021754738753792517 0.0037508170265159514 -0.002087624546389018 0.06054111184528153 0.01043812273194509" />
            <body name="head" pos="-0.002837787951692208 0.08229585059907404 0.014188939758461042">
              <joint name="head:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="head:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="head:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="head:head" type="sphere" size="0.09769895434575536" pos="-0.003318030446533342 0.09622288294946692 0.01659015223266671" />
              <body name="leftEye" pos="0.048242395178767536 0.09364700240584288 0.09364700240584288">
                <joint name="leftEye:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="leftEye:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="leftEye:Yrotation" type="hinge" axis="0 1.0 0" />
                <site name="leftEye:leftEye_End" pos="0.011637165080640173 0 0" size="0.005" />
              </body>
              <body name="rightEye" pos="-0.04256681927538312 0.09364700240584288 0.09364700240584288">
                <joint name="rightEye:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="rightEye:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="rightEye:Yrotation" type="hinge" axis="0 1.0 0" />
                <site name="rightEye:rightEye_End" pos="0.011637165080640173 0 0" size="0.005" />
              </body>
            </body>
          </body>
          <body name="rCollar" pos="-0.031215667468614292 0.22418524818368443 -0.056755759033844166">
            <joint name="rCollar:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="rCollar:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="rCollar:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="rCollar&gt;rShldr" type="capsule" size="0.04757514298575913" fromto="-0.02291975115999208 -0.005093278035553797 0.003819958526665347 -0.07924061510092742 -0.01760902557798387 0.0132067691834879" />
            <body name="rShldr" pos="-0.1021603662609195 -0.022702303613537665 0.017026727710153247">
              <joint name="rShldr:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="rShldr:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="rShldr:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="rShldr&gt;rForeArm" type="capsule" size="0.04077869398779354" fromto="-0.020348793906933216 -0.0012361205179641367 0.0003522263984326797 -0.30754010049460145 -0.018682022632732196 0.0053233495049517365" />
              <body name="rForeArm" pos="-0.3278888944015347 -0.019918143150696333 0.005675575903384416">
                <joint name="rForeArm:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="rForeArm:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="rForeArm:Yrotation" type="hinge" axis="0 1.0 0" />
                <geom name="rForeArm&gt;rHand" type="capsule" size="0.032283132740336555" fromto="-0.015396131931312378 0.0005270532504310021 0.0048199067737230115 -0.2474798598058113 0.008471937309239671 0.07747594382535103" />
                <body name="rHand" pos="-0.26287599173712367 0.008998990559670673 0.08229585059907404">
                  <joint name="rHand:Zrotation" type="hinge" axis="0 0 1.0" />
                  <joint name="rHand:Xrotation" type="hinge" axis="1.0 0 0" />
                  <joint name="rHand:Yrotation" type="hinge" axis="0 1.0 0" />
                  <geom name="rHand:hand" type="capsule" size="0.030584020490845153" fromto="-0.014257577162411092 -0.0003157132662324131 0.005519727886184935 -0.10809577046568246 -0.002393623290330387 0.041848571592592566" />
                  <body name="rThumb1" pos="-0.014188939758461042 -0.005678555208320576 0.03972903132369091">
                    <joint name="rThumb1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rThumb1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rThumb1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rThumb2" pos="-0.03922403913701183 -0.006104595814191427 0.03972903132369091">
                      <joint name="rThumb2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rThumb2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rThumb2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rThumb2:rThumb2_End" pos="-0.020746389922948756 -0.01375694054271787 0.016648355983260955" size="0.005" />
                    </body>
                  </body>
                  <body name="rIndex1" pos="-0.09030422226747158 0.01091915259102566 0.06526912288892078">
                    <joint name="rIndex1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rIndex1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rIndex1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rIndex2" pos="-0.029566622186449842 -0.010290519249495944 0.018218449684617166">
                      <joint name="rIndex2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rIndex2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rIndex2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rIndex2:rIndex2_End" pos="-0.01891411738721048 -0.002732022626458535 0.013558816764463244" size="0.005" />
                    </body>
                  </body>
                  <body name="rMid1" pos="-0.09597979817085599 0.01375694054271787 0.03972903132369091">
                    <joint name="rMid1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rMid1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rMid1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rMid2" pos="-0.03609725860651212 -0.006867297877848336 0.012390929229488604">
                      <joint name="rMid2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rMid2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rMid2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rMid2:rMid2_End" pos="-0.028926071625175485 -0.0038284068429653407 0.0097453064461787" size="0.005" />
                    </body>
                  </body>
                  <body name="rRing1" pos="-0.10274133072347066 0.006362305691169249 0.017652381746746805">
                    <joint name="rRing1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rRing1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rRing1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rRing2" pos="-0.030366565561808747 -0.009541224058051755 -0.00023089613255238437">
                      <joint name="rRing2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rRing2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rRing2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rRing2:rRing2_End" pos="-0.02721446093935168 -0.0034217317191795288 0.0019559136905889078" size="0.005" />
                    </body>
                  </body>
                  <body name="rPinky1" pos="-0.09626879074966349 -0.0005556403705938024 -0.005334445488194119">
                    <joint name="rPinky1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rPinky1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rPinky1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rPinky2" pos="-0.021266278634308643 -0.007534662183548131 -0.008157336915205529">
                      <joint name="rPinky2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rPinky2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rPinky2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rPinky2:rPinky2_End" pos="-0.01969469528048435 -0.006024154580915112 -0.007066911308571042" size="0.005" />
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="lCollar" pos="0.031215667468614292 0.22418524818368443 -0.056755759033844166">
            <joint name="lCollar:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="lCollar:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="lCollar:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="lCollar&gt;lShldr" type="capsule" size="0.04757514298575913" fromto="0.02291975115999208 -0.005093278035553797 0.003819958526665347 0.07924061510092742 -0.01760902557798387 0.0132067691834879" />
            <body name="lShldr" pos="0.1021603662609195 -0.022702303613537665 0.017026727710153247">
              <joint name="lShldr:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="lShldr:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="lShldr:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="lShldr&gt;lForeArm" type="capsule" size="0.04077869398779354" fromto="0.020348793906933216 -0.0012361205179641367 0.0003522263984326797 0.30754010049460145 -0.018682022632732196 0.0053233495049517365" />
              <body name="lForeArm" pos="0.3278888944015347 -0.019918143150696333 0.005675575903384416">
                <joint name="lForeArm:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="lForeArm:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="lForeArm:Yrotation" type="hinge" axis="0 1.0 0" />
                <geom name="lForeArm&gt;lHand" type="capsule" size="0.032283132740336555" fromto="0.015396131931312378 0.0005270532504310021 0.0048199067737230115 0.2474798598058113 0.008471937309239671 0.07747594382535103" />
                <body name="lHand" pos="0.26287599173712367 0.008998990559670673 0.08229585059907404">
                  <joint name="lHand:Zrotation" type="hinge" axis="0 0 1.0" />
                  <joint name="lHand:Xrotation" type="hinge" axis="1.0 0 0" />
                  <joint name="lHand:Yrotation" type="hinge" axis="0 1.0 0" />
                  <geom name="lHand:hand" type="capsule" size="0.030584020490845153" fromto="0.014257577162411092 -0.0003157132662324131 0.005519727886184935 0.10809577046568246 -0.002393623290330387 0.041848571592592566" />
                  <body name="lThumb1" pos="0.014188939758461042 -0.005678555208320576 0.03972903132369091">
                    <joint name="lThumb1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lThumb1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lThumb1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lThumb2" pos="0.03922403913701183 -0.006104595814191427 0.03972903132369091">
                      <joint name="lThumb2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lThumb2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lThumb2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lThumb2:lThumb2_End" pos="0.020746389922948756 -0.01375694054271787 0.016648355983260955" size="0.005" />
                    </body>
                  </body>
                  <body name="lIndex1" pos="0.09030422226747158 0.01091915259102566 0.06526912288892078">
                    <joint name="lIndex1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lIndex1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lIndex1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lIndex2" pos="0.029566622186449842 -0.010290519249495944 0.018218449684617166">
                      <joint name="lIndex2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lIndex2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lIndex2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lIndex2:lIndex2_End" pos="0.01891411738721048 -0.002732022626458535 0.013558816764463244" size="0.005" />
                    </body>
                  </body>
                  <body name="lMid1" pos="0.09597979817085599 0.01375694054271787 0.03972903132369091">
                    <joint name="lMid1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lMid1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lMid1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lMid2" pos="0.03609725860651212 -0.006867297877848336 0.012390929229488604">
                      <joint name="lMid2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lMid2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lMid2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lMid2:lMid2_End" pos="0.028926071625175485 -0.0038284068429653407 0.0097453064461787" size="0.005" />
                    </body>
                  </body>
                  <body name="lRing1" pos="0.10274133072347066 0.006362305691169249 0.017652381746746805">
                    <joint name="lRing1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lRing1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lRing1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lRing2" pos="0.030366565561808747 -0.009541224058051755 -0.00023089613255238437">
                      <joint name="lRing2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lRing2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lRing2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lRing2:lRing2_End" pos="0.02721446093935168 -0.0034217317191795288 0.0019559136905889078" size="0.005" />
                    </body>
                  </body>
                  <body name="lPinky1" pos="0.09626879074966349 -0.0005556403705938024 -0.005334445488194119">
                    <joint name="lPinky1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lPinky1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lPinky1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lPinky2" pos="0.021266278634308643 -0.007534662183548131 -0.008157336915205529">
                      <joint name="lPinky2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lPinky2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lPinky2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lPinky2:lPinky2_End" pos="0.01969469528048435 -0.006024154580915112 -0.007066911308571042" size="0.005" />
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="rButtock" pos="-0.1021603662609195 0.050634777042503853 0.014188939758461042">
        <joint name="rButtock:Zrotation" type="hinge" axis="0 0 1.0" />
        <joint name="rButtock:Xrotation" type="hinge" axis="1.0 0 0" />
        <joint name="rButtock:Yrotation" type="hinge" axis="0 1.0 0" />
        <geom name="rButtock&gt;rThigh" type="capsule" size="0.07646005122711289" fromto="0 0 0 0 -0.019864515661845456 -0.025540091565229874" />
        <body name="rThigh" pos="0 -0.019864515661845456 -0.025540091565229874">
          <joint name="rThigh:Zrotation" type="hinge" axis="0 0 1.0" />
          <joint name="rThigh:Xrotation" type="hinge" axis="1.0 0 0" />
          <joint name="rThigh:Yrotation" type="hinge" axis="0 1.0 0" />
          <geom name="rThigh&gt;rShin" type="capsule" size="0.061168040981690305" fromto="0 -0.030577986222074742 0.0006075096600412199 0 -0.3979279944834487 0.007905854195035403" />
          <body name="rShin" pos="0 -0.4285059807055234 0.008513363855076624">
            <joint name="rShin:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="rShin:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="rShin:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="rShin&gt;rFoot" type="capsule" size="0.04757514298575913" fromto="0.00038323320075988145 -0.023632714046859352 -0.00268263240531917 0.008130130654316742 -0.5013580570161991 -0.056910914580217194" />
            <body name="rFoot" pos="0.008513363855076624 -0.5249907710630585 -0.059593546985536365">
              <joint name="rFoot:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="rFoot:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="rFoot:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="rFoot:foot" type="capsule" size="0.023787571492879564" fromto="0.008412461503741397 -0.05451384154725934 -0.03481963039251485 -0.00967379509815254 -0.06537458655660335 0.14355553598319962" rgba="0.55 0.6 0.7 1" />
              <site name="rFoot:rFoot_End" pos="-0.013058293535188396 -0.04305542528491333 0.14085408911929487" size="0.005" />
            </body>
          </body>
        </body>
      </body>
      <body name="lButtock" pos="0.1021603662609195 0.050634777042503853 0.014188939758461042">
        <joint name="lButtock:Zrotation" type="hinge" axis="0 0 1.0" />
        <joint name="lButtock:Xrotation" type="hinge" axis="1.0 0 0" />
        <joint name="lButtock:Yrotation" type="hinge" axis="0 1.0 0" />
        <geom name="lButtock&gt;lThigh" type="capsule" size="0.07646005122711289" fromto="0 0 0 0 -0.019864515661845456 -0.025540091565229874" />
        <body name="lThigh" pos="0 -0.019864515661845456 -0.025540091565229874">
          <joint name="lThigh:Zrotation" type="hinge" axis="0 0 1.0" />
          <joint name="lThigh:Xrotation" type="hinge" axis="1.0 0 0" />
          <joint name="lThigh:Yrotation" type="hinge" axis="0 1.0 0" />
          <geom name="lThigh&gt;lShin" type="capsule" size="0.061168040981690305" fromto="0 -0.030577986222074742 0.0006075096600412199 0 -0.3979279944834487 0.007905854195035403" />
          <body name="lShin" pos="0 -0.4285059807055234 0.008513363855076624">
            <joint name="lShin:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="lShin:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="lShin:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="lShin&gt;lFoot" type="capsule" size="0.04757514298575913" fromto="-0.00038323320075988145 -0.023632714046859352 -0.00268263240531917 -0.008130130654316742 -0.5013580570161991 -0.056910914580217194" />
            <body name="lFoot" pos="-0.008513363855076624 -0.5249907710630585 -0.059593546985536365">
              <joint name="lFoot:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="lFoot:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="lFoot:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="lFoot:foot" type="capsule" size="0.023787571492879564" fromto="-0.00796972949762049 -0.053336245471891766 -0.034048591471966504 0.008630950965889768 -0.06538840622813635 0.13868917875454245" rgba="0.55 0.6 0.7 1" />
              <site name="lFoot:lFoot_End" pos="0.013058293535188396 -0.04305542528491333 0.14085408911929487" size="0.005" />
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="hip" body2="chest" />
    <exclude body1="hip" body2="rThigh" />
    <exclude body1="hip" body2="lThigh" />
    <exclude body1="abdomen" body2="neck" />
    <exclude body1="abdomen" body2="rCollar" />
    <exclude body1="abdomen" body2="lCollar" />
    <exclude body1="abdomen" body2="rButtock" />
    <exclude body1="abdomen" body2="lButtock" />
    <exclude body1="chest" body2="head" />
    <exclude body1="chest" body2="rShldr" />
    <exclude body1="chest" body2="lShldr" />
    <exclude body1="neck" body2="rCollar" />
    <exclude body1="neck" body2="lCollar" />
    <exclude body1="rCollar" body2="rForeArm" />
    <exclude body1="rCollar" body2="lCollar" />
    <exclude body1="rShldr" body2="rHand" />
    <exclude body1="lCollar" body2="lForeArm" />
    <exclude body1="lShldr" body2="lHand" />
    <exclude body1="rButtock" body2="rShin" />
    <exclude body1="rButtock" body2="lButtock" />
    <exclude body1="rThigh" body2="rFoot" />
    <exclude body1="lButtock" body2="lShin" />
    <exclude body1="lThigh" body2="lFoot" />
  </contact>
</mujoco>
