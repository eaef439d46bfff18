<mujoco model="cmu_salsa_61_01">
  <compiler angle="radian" boundmass="1e-5" boundinertia="1e-9" autolimits="true" />
  <option timestep="0.005" gravity="0 0 -9.81" />
  <size memory="8M" />
  <custom>
    <text name="hhtsim.humanoid" data="{&quot;format&quot;:&quot;hhtsim.humanoid&quot;,&quot;version&quot;:1,&quot;skeleton&quot;:{&quot;joint_names&quot;:[&quot;hip&quot;,&quot;abdomen&quot;,&quot;chest&quot;,&quot;neck&quot;,&quot;head&quot;,&quot;leftEye&quot;,&quot;rightEye&quot;,&quot;rCollar&quot;,&quot;rShldr&quot;,&quot;rForeArm&quot;,&quot;rHand&quot;,&quot;rThumb1&quot;,&quot;rThumb2&quot;,&quot;rIndex1&quot;,&quot;rIndex2&quot;,&quot;rMid1&quot;,&quot;rMid2&quot;,&quot;rRing1&quot;,&quot;rRing2&quot;,&quot;rPinky1&quot;,&quot;rPinky2&quot;,&quot;lCollar&quot;,&quot;lShldr&quot;,&quot;lForeArm&quot;,&quot;lHand&quot;,&quot;lThumb1&quot;,&quot;lThumb2&quot;,&quot;lIndex1&quot;,&quot;lIndex2&quot;,&quot;lMid1&quot;,&quot;lMid2&quot;,&quot;lRing1&quot;,&quot;lRing2&quot;,&quot;lPinky1&quot;,&quot;lPinky2&quot;,&quot;rButtock&quot;,&quot;rThigh&quot;,&quot;rShin&quot;,&quot;rFoot&quot;,&quot;lButtock&quot;,&quot;lThigh&quot;,&quot;lShin&quot;,&quot;lFoot&quot;],&quot;parents&quot;:[-1,0,1,2,3,4,4,2,7,8,9,10,11,10,13,10,15,10,17,10,19,2,21,22,23,24,25,24,27,24,29,24,31,24,33,0,35,36,37,0,39,40,41],&quot;offsets&quot;:[[0.0,0.0,0.0],[0.0,0.161626,-0.005715],[0.0,0.09144,-0.00381],[0.0,0.173355,-0.017145],[-0.001905,0.055245,0.009525],[0.032385,0.062865,0.062865],[-0.028575,0.062865,0.062865],[-0.020955,0.150495,-0.0381],[-0.06858,-0.01524,0.01143],[-0.220111,-0.013371,0.00381],[-0.176468,0.006041,0.055245],[-0.009525,-0.003812,0.02667],[-0.026331,-0.004098,0.02667],[-0.060621,0.00733,0.043815],[-0.019848,-0.006908,0.01223],[-0.064431,0.009235,0.02667],[-0.024232,-0.00461,0.008318],[-0.06897,0.004271,0.01185],[-0.020385,-0.006405,-0.000155],[-0.064625,-0.000373,-0.003581],[-0.014276,-0.005058,-0.005476],[0.020955,0.150495,-0.0381],[0.06858,-0.01524,0.01143],[0.220111,-0.013371,0.00381],[0.176468,0.006041,0.055245],[0.009525,-0.003812,0.02667],[0.026331,-0.004098,0.02667],[0.060621,0.00733,0.043815],[0.019848,-0.006908,0.01223],[0.064431,0.009235,0.02667],[0.024232,-0.00461,0.008318],[0.06897,0.004271,0.01185],[0.020385,-0.006405,-0.000155],[0.064625,-0.000373,-0.003581],[0.014276,-0.005058,-0.005476],[-0.06858,0.033991,0.009525],[0.0,-0.013335,-0.017145],[0.0,-0.287655,0.005715],[0.005715,-0.352425,-0.040005],[0.06858,0.033991,0.009525],[0.0,-0.013335,-0.017145],[0.0,-0.287655,0.005715],[-0.005715,-0.352425,-0.040005]],&quot;channels&quot;:[[&quot;Xposition&quot;,&quot;Yposition&quot;,&quot;Zposition&quot;,&quot;Zrotation&quot;,&quot;Yrotation&quot;,&quot;Xrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;],[&quot;Zrotation&quot;,&quot;Xrotation&quot;,&quot;Yrotation&quot;]],&quot;end_site_parents&quot;:[5,6,12,14,16,18,20,26,28,30,32,34,38,42],&quot;end_site_offsets&quot;:[[0.007812,0.0,0.0],[0.007812,0.0,0.0],[-0.013927,-0.009235,0.011176],[-0.012697,-0.001834,0.009102],[-0.019418,-0.00257,0.006542],[-0.018269,-0.002297,0.001313],[-0.013221,-0.004044,-0.004744],[0.013927,-0.009235,0.011176],[0.012697,-0.001834,0.009102],[0.019418,-0.00257,0.006542],[0.018269,-0.002297,0.001313],[0.013221,-0.004044,-0.004744],[-0.008766,-0.028903,0.094555],[0.008766,-0.028903,0.094555]],&quot;position_replaces_offset&quot;:[false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false,false],&quot;length_unit_m&quot;:1.470473783619269,&quot;up_axis&quot;:&quot;Y&quot;},&quot;joint_bodies&quot;:[&quot;hip&quot;,&quot;abdomen&quot;,&quot;chest&quot;,&quot;neck&quot;,&quot;head&quot;,&quot;leftEye&quot;,&quot;rightEye&quot;,&quot;rCollar&quot;,&quot;rShldr&quot;,&quot;rForeArm&quot;,&quot;rHand&quot;,&quot;rThumb1&quot;,&quot;rThumb2&quot;,&quot;rIndex1&quot;,&quot;rIndex2&quot;,&quot;rMid1&quot;,&quot;rMid2&quot;,&quot;rRing1&quot;,&quot;rRing2&quot;,&quot;rPinky1&quot;,&quot;rPinky2&quot;,&quot;lCollar&quot;,&quot;lShldr&quot;,&quot;lForeArm&quot;,&quot;lHand&quot;,&quot;lThumb1&quot;,&quot;lThumb2&quot;,&quot;lIndex1&quot;,&quot;lIndex2&quot;,&quot;lMid1&quot;,&quot;lMid2&quot;,&quot;lRing1&quot;,&quot;lRing2&quot;,&quot;lPinky1&quot;,&quot;lPinky2&quot;,&quot;rButtock&quot;,&quot;rThigh&quot;,&quot;rShin&quot;,&quot;rFoot&quot;,&quot;lButtock&quot;,&quot;lThigh&quot;,&quot;lShin&quot;,&quot;lFoot&quot;],&quot;foot_geoms&quot;:{&quot;left&quot;:[&quot;lFoot:foot&quot;],&quot;right&quot;:[&quot;rFoot:foot&quot;]},&quot;geom_parts&quot;:{&quot;floor&quot;:&quot;floor&quot;,&quot;hip&gt;abdomen&quot;:&quot;torso&quot;,&quot;hip&gt;rButtock&quot;:&quot;torso&quot;,&quot;hip&gt;lButtock&quot;:&quot;torso&quot;,&quot;abdomen&gt;chest&quot;:&quot;torso&quot;,&quot;chest&gt;neck&quot;:&quot;torso&quot;,&quot;chest&gt;rCollar&quot;:&quot;torso&quot;,&quot;chest&gt;lCollar&quot;:&quot;torso&quot;,&quot;neck&gt;head&quot;:&quot;head&quot;,&quot;rCollar&gt;rShldr&quot;:&quot;right_arm&quot;,&quot;rShldr&gt;rForeArm&quot;:&quot;right_arm&quot;,&quot;rForeArm&gt;rHand&quot;:&quot;right_arm&quot;,&quot;lCollar&gt;lShldr&quot;:&quot;left_arm&quot;,&quot;lShldr&gt;lForeArm&quot;:&quot;left_arm&quot;,&quot;lForeArm&gt;lHand&quot;:&quot;left_arm&quot;,&quot;rButtock&gt;rThigh&quot;:&quot;torso&quot;,&quot;rThigh&gt;rShin&quot;:&quot;right_leg&quot;,&quot;rShin&gt;rFoot&quot;:&quot;right_leg&quot;,&quot;lButtock&gt;lThigh&quot;:&quot;torso&quot;,&quot;lThigh&gt;lShin&quot;:&quot;left_leg&quot;,&quot;lShin&gt;lFoot&quot;:&quot;left_leg&quot;,&quot;head:head&quot;:&quot;head&quot;,&quot;lHand:hand&quot;:&quot;left_hand&quot;,&quot;rHand:hand&quot;:&quot;right_hand&quot;,&quot;lFoot:foot&quot;:&quot;left_foot&quot;,&quot;rFoot:foot&quot;:&quot;right_foot&quot;},&quot;height_m&quot;:1.698903240723333,&quot;build&quot;:{&quot;reference&quot;:&quot;cmu/61_01_scaled.bvh&quot;,&quot;reference_frames&quot;:2241,&quot;rest_pose&quot;:{&quot;pose&quot;:&quot;zero pose (BVH OFFSETs)&quot;},&quot;zero_pose_upright&quot;:true,&quot;feet_fitted&quot;:{&quot;left&quot;:true,&quot;right&quot;:true},&quot;foot_planted_frames&quot;:{&quot;left&quot;:{&quot;heel&quot;:451,&quot;tip&quot;:466},&quot;right&quot;:{&quot;heel&quot;:336,&quot;tip&quot;:398}},&quot;density_kg_m3&quot;:1000.0,&quot;n_excludes&quot;:23,&quot;n_rest_touching&quot;:6},&quot;mass_kg&quot;:67.48712443796418}" />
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
      <geom name="hip&gt;abdomen" type="capsule" size="0.08154735555472" fromto="0 0 0 0 0.23766679575124794 -0.00840375767338412" />
      <geom name="hip&gt;rButtock" type="capsule" size="0.07645064583254998" fromto="0 0 0 -0.10084509208060946 0.04998287437900257 0.014006262788973538" />
      <geom name="hip&gt;lButtock" type="capsule" size="0.07645064583254998" fromto="0 0 0 0.10084509208060946 0.04998287437900257 0.014006262788973538" />
      <body name="abdomen" pos="0 0.23766679575124794 -0.00840375767338412">
        <joint name="abdomen:Zrotation" type="hinge" axis="0 0 1.0" />
        <joint name="abdomen:Xrotation" type="hinge" axis="1.0 0 0" />
        <joint name="abdomen:Yrotation" type="hinge" axis="0 1.0 0" />
        <geom name="abdomen&gt;chest" type="capsule" size="0.08154735555472" fromto="0 0 0 0 0.13446012277414593 -0.005602505115589415" />
        <body name="chest" pos="0 0.13446012277414593 -0.005602505115589415">
          <joint name="chest:Zrotation" type="hinge" axis="0 0 1.0" />
          <joint name="chest:Xrotation" type="hinge" axis="1.0 0 0" />
          <joint name="chest:Yrotation" type="hinge" axis="0 1.0 0" />
          <geom name="chest&gt;neck" type="capsule" size="0.08154735555472" fromto="0 0 0 0 0.25491398275931837 -0.025211273020152365" />
          <geom name="chest&gt;rCollar" type="capsule" size="0.04756929074025333" fromto="-0.0031816454533444677 0.02284999916492845 -0.00578480991517176 -0.027632132682397316 0.19844895290085343 -0.05024024124072239" />
          <geom name="chest&gt;lCollar" type="capsule" size="0.04756929074025333" fromto="0.0031816454533444677 0.02284999916492845 -0.00578480991517176 0.027632132682397316 0.19844895290085343 -0.05024024124072239" />
          <body name="neck" pos="0 0.25491398275931837 -0.025211273020152365">
            <joint name="neck:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="neck:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="neck:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="neck&gt;head" type="capsule" size="0.04417148425880666" fromto="-0.0007500711272743335 0.021752062690955677 0.003750355636371668 -0.0020511814305203737 0.059484261485090846 0.01025590715260187" />
            <body name="head" pos="-0.0028012525577947073 0.08123632417604652 0.014006262788973538">
              <joint name="head:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="head:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="head:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="head:head" type="sphere" size="0.09768693634159166" pos="-0.0033176222937133988 0.09621104651768855 0.016588111468566993" />
              <body name="leftEye" pos="0.04762129348251002 0.09244133440722535 0.09244133440722535">
                <joint name="leftEye:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="leftEye:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="leftEye:Yrotation" type="hinge" axis="0 1.0 0" />
                <site name="leftEye:leftEye_End" pos="0.011487341197633729 0 0" size="0.005" />
              </body>
              <body name="rightEye" pos="-0.042018788366920606 0.09244133440722535 0.09244133440722535">
                <joint name="rightEye:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="rightEye:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="rightEye:Yrotation" type="hinge" axis="0 1.0 0" />
                <site name="rightEye:rightEye_End" pos="0.011487341197633729 0 0" size="0.005" />
              </body>
            </body>
          </body>
          <body name="rCollar" pos="-0.030813778135741782 0.22129895206578187 -0.05602505115589415">
            <joint name="rCollar:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="rCollar:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="rCollar:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="rCollar&gt;rShldr" type="capsule" size="0.04756929074025333" fromto="-0.02291693178831389 -0.005092651508514198 0.003819488631385648 -0.07792816029229557 -0.017317368953843462 0.012988026715382593" />
            <body name="rShldr" pos="-0.10084509208060946 -0.02241002046235766 0.01680751534676824">
              <joint name="rShldr:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="rShldr:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="rShldr:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="rShldr&gt;rForeArm" type="capsule" size="0.04077367777736" fromto="-0.020346290790174828 -0.0012359684620733523 0.0003521830708622745 -0.3033211641960461 -0.018425736498699892 0.00525032204472714" />
              <body name="rForeArm" pos="-0.3236674549862209 -0.019661704960773244 0.005602505115589415">
                <joint name="rForeArm:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="rForeArm:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="rForeArm:Yrotation" type="hinge" axis="0 1.0 0" />
                <geom name="rForeArm&gt;rHand" type="capsule" size="0.03227916157374333" fromto="-0.01539423804433176 0.0005269884173097001 0.004819313874238435 -0.24409732960339342 0.008356143709534304 0.07641701030180809" />
                <body name="rHand" pos="-0.2594915676477252 0.008883132126844004 0.08123632417604652">
                  <joint name="rHand:Zrotation" type="hinge" axis="0 0 1.0" />
                  <joint name="rHand:Xrotation" type="hinge" axis="1.0 0 0" />
                  <joint name="rHand:Yrotation" type="hinge" axis="0 1.0 0" />
                  <geom name="rHand:hand" type="capsule" size="0.030580258333019993" fromto="-0.01425582332970275 -0.00031567443016325007 0.005519048901305688 -0.10634046667905012 -0.002354754646282726 0.04116901719499516" />
                  <body name="rThumb1" pos="-0.014006262788973538 -0.005605446063156653 0.0392175358091259">
                    <joint name="rThumb1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rThumb1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rThumb1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rThumb2" pos="-0.03871904519647897 -0.006026001565271764 0.0392175358091259">
                      <joint name="rThumb2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rThumb2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rThumb2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rThumb2:rThumb2_End" pos="-0.02047928838446556 -0.013579825391723949 0.01643401500572895" size="0.005" />
                    </body>
                  </body>
                  <body name="rIndex1" pos="-0.08914159123678371 0.010778572833929242 0.06442880882927828">
                    <joint name="rIndex1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rIndex1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rIndex1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rIndex2" pos="-0.02918596365727525 -0.01015803289724191 0.01798389437366366">
                      <joint name="rIndex2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rIndex2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rIndex2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rIndex2:rIndex2_End" pos="-0.018670605630613856 -0.002696848919157739 0.013384252378502586" size="0.005" />
                    </body>
                  </body>
                  <body name="rMid1" pos="-0.09474409635237312 0.013579825391723949 0.0392175358091259">
                    <joint name="rMid1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rMid1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rMid1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rMid2" pos="-0.03563252072466212 -0.00677888414248483 0.01223140093214508">
                      <joint name="rMid2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rMid2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rMid2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rMid2:rMid2_End" pos="-0.028553659930318966 -0.003779117623901521 0.009619839492437257" size="0.005" />
                    </body>
                  </body>
                  <body name="rRing1" pos="-0.10141857685622098 0.006280393529837897 0.017425114335888336">
                    <joint name="rRing1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rRing1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rRing1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rRing2" pos="-0.029975608079078796 -0.009418384584081417 -0.00022792343646098668">
                      <joint name="rRing2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rRing2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rRing2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rRing2:rRing2_End" pos="-0.026864085552940425 -0.003377678280973461 0.0019307320778921" size="0.005" />
                    </body>
                  </body>
                  <body name="rPinky1" pos="-0.09502936826639526 -0.0005484867212899873 -0.005265766619140602">
                    <joint name="rPinky1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="rPinky1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="rPinky1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="rPinky2" pos="-0.020992483734948685 -0.007437656397546262 -0.008052314439099116">
                      <joint name="rPinky2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="rPinky2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="rPinky2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="rPinky2:rPinky2_End" pos="-0.019441133893230354 -0.005946595980956324 -0.006975927629489812" size="0.005" />
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="lCollar" pos="0.030813778135741782 0.22129895206578187 -0.05602505115589415">
            <joint name="lCollar:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="lCollar:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="lCollar:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="lCollar&gt;lShldr" type="capsule" size="0.04756929074025333" fromto="0.02291693178831389 -0.005092651508514198 0.003819488631385648 0.07792816029229557 -0.017317368953843462 0.012988026715382593" />
            <body name="lShldr" pos="0.10084509208060946 -0.02241002046235766 0.01680751534676824">
              <joint name="lShldr:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="lShldr:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="lShldr:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="lShldr&gt;lForeArm" type="capsule" size="0.04077367777736" fromto="0.020346290790174828 -0.0012359684620733523 0.0003521830708622745 0.3033211641960461 -0.018425736498699892 0.00525032204472714" />
              <body name="lForeArm" pos="0.3236674549862209 -0.019661704960773244 0.005602505115589415">
                <joint name="lForeArm:Zrotation" type="hinge" axis="0 0 1.0" />
                <joint name="lForeArm:Xrotation" type="hinge" axis="1.0 0 0" />
                <joint name="lForeArm:Yrotation" type="hinge" axis="0 1.0 0" />
                <geom name="lForeArm&gt;lHand" type="capsule" size="0.03227916157374333" fromto="0.01539423804433176 0.0005269884173097001 0.004819313874238435 0.24409732960339342 0.008356143709534304 0.07641701030180809" />
                <body name="lHand" pos="0.2594915676477252 0.008883132126844004 0.08123632417604652">
                  <joint name="lHand:Zrotation" type="hinge" axis="0 0 1.0" />
                  <joint name="lHand:Xrotation" type="hinge" axis="1.0 0 0" />
                  <joint name="lHand:Yrotation" type="hinge" axis="0 1.0 0" />
                  <geom name="lHand:hand" type="capsule" size="0.030580258333019993" fromto="0.01425582332970275 -0.00031567443016325007 0.005519048901305688 0.10634046667905012 -0.002354754646282726 0.04116901719499516" />
                  <body name="lThumb1" pos="0.014006262788973538 -0.005605446063156653 0.0392175358091259">
                    <joint name="lThumb1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lThumb1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lThumb1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lThumb2" pos="0.03871904519647897 -0.006026001565271764 0.0392175358091259">
                      <joint name="lThumb2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lThumb2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lThumb2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lThumb2:lThumb2_End" pos="0.02047928838446556 -0.013579825391723949 0.01643401500572895" size="0.005" />
                    </body>
                  </body>
                  <body name="lIndex1" pos="0.08914159123678371 0.010778572833929242 0.06442880882927828">
                    <joint name="lIndex1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lIndex1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lIndex1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lIndex2" pos="0.02918596365727525 -0.01015803289724191 0.01798389437366366">
                      <joint name="lIndex2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lIndex2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lIndex2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lIndex2:lIndex2_End" pos="0.018670605630613856 -0.002696848919157739 0.013384252378502586" size="0.005" />
                    </body>
                  </body>
                  <body name="lMid1" pos="0.09474409635237312 0.013579825391723949 0.0392175358091259">
                    <joint name="lMid1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lMid1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lMid1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lMid2" pos="0.03563252072466212 -0.00677888414248483 0.01223140093214508">
                      <joint name="lMid2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lMid2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lMid2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lMid2:lMid2_End" pos="0.028553659930318966 -0.003779117623901521 0.009619839492437257" size="0.005" />
                    </body>
                  </body>
                  <body name="lRing1" pos="0.10141857685622098 0.006280393529837897 0.017425114335888336">
                    <joint name="lRing1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lRing1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lRing1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lRing2" pos="0.029975608079078796 -0.009418384584081417 -0.00022792343646098668">
                      <joint name="lRing2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lRing2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lRing2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lRing2:lRing2_End" pos="0.026864085552940425 -0.003377678280973461 0.0019307320778921" size="0.005" />
                    </body>
                  </body>
                  <body name="lPinky1" pos="0.09502936826639526 -0.0005484867212899873 -0.005265766619140602">
                    <joint name="lPinky1:Zrotation" type="hinge" axis="0 0 1.0" />
                    <joint name="lPinky1:Xrotation" type="hinge" axis="1.0 0 0" />
                    <joint name="lPinky1:Yrotation" type="hinge" axis="0 1.0 0" />
                    <body name="lPinky2" pos="0.020992483734948685 -0.007437656397546262 -0.008052314439099116">
                      <joint name="lPinky2:Zrotation" type="hinge" axis="0 0 1.0" />
                      <joint name="lPinky2:Xrotation" type="hinge" axis="1.0 0 0" />
                      <joint name="lPinky2:Yrotation" type="hinge" axis="0 1.0 0" />
                      <site name="lPinky2:lPinky2_End" pos="0.019441133893230354 -0.005946595980956324 -0.006975927629489812" size="0.005" />
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="rButtock" pos="-0.10084509208060946 0.04998287437900257 0.014006262788973538">
        <joint name="rButtock:Zrotation" type="hinge" axis="0 0 1.0" />
        <joint name="rButtock:Xrotation" type="hinge" axis="1.0 0 0" />
        <joint name="rButtock:Yrotation" type="hinge" axis="0 1.0 0" />
        <geom name="rButtock&gt;rThigh" type="capsule" size="0.07645064583254998" fromto="0 0 0 0 -0.01960876790456295 -0.025211273020152365" />
        <body name="rThigh" pos="0 -0.01960876790456295 -0.025211273020152365">
          <joint name="rThigh:Zrotation" type="hinge" axis="0 0 1.0" />
          <joint name="rThigh:Xrotation" type="hinge" axis="1.0 0 0" />
          <joint name="rThigh:Yrotation" type="hinge" axis="0 1.0 0" />
          <geom name="rThigh&gt;rShin" type="capsule" size="0.061160516666039985" fromto="0 -0.030574224806528428 0.0006074349299310282 0 -0.39241491142047236 0.007796322743453092" />
          <body name="rShin" pos="0 -0.4229891362270008 0.00840375767338412">
            <joint name="rShin:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="rShin:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="rShin:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="rShin&gt;rFoot" type="capsule" size="0.04756929074025333" fromto="0.00038318605902501593 -0.02362980697320932 -0.002682302413175112 0.008020571614359104 -0.4946019162188115 -0.056144001300513745" />
            <body name="rFoot" pos="0.00840375767338412 -0.5182317231920208 -0.058826303713688854">
              <joint name="rFoot:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="rFoot:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="rFoot:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="rFoot:foot" type="capsule" size="0.023784645370126666" fromto="-0.0008432973576710786 -0.06981762421157914 -0.032618833630990884 -0.011731874770320573 -0.07021285683904405 0.13758802199090292" rgba="0.55 0.6 0.7 1" />
              <site name="rFoot:rFoot_End" pos="-0.01289017318720651 -0.04250110376794773 0.13904064861011997" size="0.005" />
            </body>
          </body>
        </body>
      </body>
      <body name="lButtock" pos="0.10084509208060946 0.04998287437900257 0.014006262788973538">
        <joint name="lButtock:Zrotation" type="hinge" axis="0 0 1.0" />
        <joint name="lButtock:Xrotation" type="hinge" axis="1.0 0 0" />
        <joint name="lButtock:Yrotation" type="hinge" axis="0 1.0 0" />
        <geom name="lButtock&gt;lThigh" type="capsule" size="0.07645064583254998" fromto="0 0 0 0 -0.01960876790456295 -0.025211273020152365" />
        <body name="lThigh" pos="0 -0.01960876790456295 -0.025211273020152365">
          <joint name="lThigh:Zrotation" type="hinge" axis="0 0 1.0" />
          <joint name="lThigh:Xrotation" type="hinge" axis="1.0 0 0" />
          <joint name="lThigh:Yrotation" type="hinge" axis="0 1.0 0" />
          <geom name="lThigh&gt;lShin" type="capsule" size="0.061160516666039985" fromto="0 -0.030574224806528428 0.0006074349299310282 0 -0.39241491142047236 0.007796322743453092" />
          <body name="lShin" pos="0 -0.4229891362270008 0.00840375767338412">
            <joint name="lShin:Zrotation" type="hinge" axis="0 0 1.0" />
            <joint name="lShin:Xrotation" type="hinge" axis="1.0 0 0" />
            <joint name="lShin:Yrotation" type="hinge" axis="0 1.0 0" />
            <geom name="lShin&gt;lFoot" type="capsule" size="0.04756929074025333" fromto="-0.00038318605902501593 -0.02362980697320932 -0.002682302413175112 -0.008020571614359104 -0.4946019162188115 -0.056144001300513745" />
            <body name="lFoot" pos="-0.00840375767338412 -0.5182317231920208 -0.058826303713688854">
              <joint name="lFoot:Zrotation" type="hinge" axis="0 0 1.0" />
              <joint name="lFoot:Xrotation" type="hinge" axis="1.0 0 0" />
              <joint name="lFoot:Yrotation" type="hinge" axis="0 1.0 0" />
              <geom name="lFoot:foot" type="capsule" size="0.023784645370126666" fromto="-0.0019863339487374166 -0.07622046622722778 -0.037175687483611594 0.013178431237974922 -0.08208417650037135 0.14219850211769955" rgba="0.55 0.6 0.7 1" />
              <site name="lFoot:lFoot_End" pos="0.01289017318720651 -0.04250110376794773 0.13904064861011997" size="0.005" />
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
