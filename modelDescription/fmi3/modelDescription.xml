<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TailBoom" instantiationToken="{f0149a28-3f97-d14c-bbfd-1519c82fab3a}" description="Helicopter tail-boom vibrations: modal Euler-Bernoulli beam in vertical and lateral bending and in torsion (Batrakov et al. 2017, with taper, concentrated masses, a flexible root and a moving fuselage), exact modal integration" version="0.1.0" generationTool="tailboom 0.1.0 (Rust)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="TailBoom" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="TailBoom" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="2" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/m">
      <BaseUnit/>
      <DisplayUnit name="µε" factor="1000000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="rad/(N.m)">
      <BaseUnit kg="-1" m="-2" s="2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="0.000000001"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m (mm)" unit="m" displayUnit="mm"/>
    <Float64Type name="kg/m3" unit="kg/m3"/>
    <Float64Type name="Pa (GPa)" unit="Pa" displayUnit="GPa"/>
    <Float64Type name="kg/m" unit="kg/m"/>
    <Float64Type name="Pa" unit="Pa"/>
    <Float64Type name="m2" unit="m2"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="m/s (mm/s)" unit="m/s" displayUnit="mm/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="m/m (µε)" unit="m/m" displayUnit="µε"/>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="m4" unit="m4"/>
    <Float64Type name="N.m2" unit="N.m2"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="rad/(N.m)" unit="rad/(N.m)"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="N.m/m" unit="N.m/m"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="m/s" unit="m/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, parameter summaries and other events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Rejected calls and arguments: the variable and value"/>
    <Category name="logStatusFatal" description="Internal failures; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.0004611950486099582"/>
  <ModelVariables>
    <Float64 name="L" valueReference="0" description="Boom length (Table 2)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="4"/>
    <Float64 name="D1" valueReference="1" description="Boom diameter at the fuselage (clamped) end" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" start="0.546"/>
    <Float64 name="D2" valueReference="2" description="Boom diameter at the free end" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" start="0.346"/>
    <Float64 name="delta" valueReference="3" description="Skin (wall) thickness" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" start="0.001"/>
    <Float64 name="delta_s" valueReference="4" description="Stringer thickness" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" start="0.003"/>
    <Float64 name="L_s" valueReference="5" description="Stringer (flange) length" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" start="0.015"/>
    <Int32 name="N_s" valueReference="6" description="Number of stringers" causality="parameter" variability="fixed" initial="exact" min="0" max="1000" start="10"/>
    <Float64 name="rho_b" valueReference="7" description="Boom material density" causality="parameter" variability="fixed" initial="exact" declaredType="kg/m3" start="2700"/>
    <Float64 name="E" valueReference="8" description="Young&apos;s modulus of the boom material" causality="parameter" variability="fixed" initial="exact" declaredType="Pa (GPa)" start="72000000000"/>
    <Float64 name="m_c" valueReference="9" description="Mass of internal equipment per unit length (paper section 5)" causality="parameter" variability="fixed" initial="exact" declaredType="kg/m" start="30"/>
    <Float64 name="gamma" valueReference="10" description="Equivalent-diameter parameter: D = (D1 + D2)/2 (1 + gamma) (Table 3)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Boolean name="paperSection" valueReference="11" description="true: the paper&apos;s section formulas as printed (2 pi delta D, (D - delta)^4); false: standard thin wall (pi delta D, (D - 2 delta)^4)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="paperRoots" valueReference="12" description="true: the paper&apos;s rounded eigenvalues 1.875, 4.694, 7.855, (2n-1)pi/2; false: exact roots of cos a cosh a = -1" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="nModes" valueReference="13" description="Number of cantilever modes kept (1...10)" causality="parameter" variability="fixed" initial="exact" min="1" max="10" start="4"/>
    <Float64 name="zeta" valueReference="14" description="Modal damping ratio of every mode, in [0, 1)" causality="parameter" variability="tunable" initial="exact" min="0" start="0"/>
    <Float64 name="q_inf" valueReference="15" description="Free-stream dynamic pressure of the rotor load (0.5 rho V^2, V = 0.15 * 0.64 * 340.3 m/s)" causality="parameter" variability="tunable" initial="exact" declaredType="Pa" start="653.7"/>
    <Float64 name="S_F" valueReference="16" description="Fuselage reference area of the rotor load" causality="parameter" variability="tunable" initial="exact" declaredType="m2" start="4.269"/>
    <Int32 name="loadShape" valueReference="17" description="How F_z is spread along the boom: 1 half-sine pi/2 sin(pi x/L) (paper), 2 uniform" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Boolean name="rotor.enabled" valueReference="18" description="Add the paper&apos;s built-in rotor load q_inf S_F/L c_F(t, x) (eq. 2, section 5)" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Float64 name="rotor.f" valueReference="19" description="Main rotor frequency" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="6.023"/>
    <Int32 name="rotor.N" valueReference="20" description="Number of main rotor blades N (harmonic and exponent of eq. 2)" causality="parameter" variability="fixed" initial="exact" min="1" max="16" start="4"/>
    <Float64 name="rotor.alpha1" valueReference="21" description="alpha1 of eq. 2 (load scale)" causality="parameter" variability="fixed" initial="exact" start="0.0189"/>
    <Float64 name="rotor.alpha2" valueReference="22" description="alpha2 of eq. 2" causality="parameter" variability="fixed" initial="exact" start="-0.329"/>
    <Float64 name="rotor.alpha3" valueReference="23" description="alpha3 of eq. 2" causality="parameter" variability="fixed" initial="exact" start="0.7891"/>
    <Float64 name="rotor.phase" valueReference="24" description="Phase of eq. 2 (the paper&apos;s gamma = 0.15 rad)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="0.15"/>
    <Float64 name="F_z" valueReference="25" description="Total vertical load on the boom (up positive), spread by loadShape" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="q_z" valueReference="26" description="Vertical load per length on strips 1…20" causality="input" variability="continuous" declaredType="N/m" start="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
      <Dimension start="20"/>
    </Float64>
    <Float64 name="F_tip_z" valueReference="46" description="Vertical point force at the boom tip (up positive)" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="tip.w" valueReference="47" description="Tip deflection w(L), up positive" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="tip.w_dot" valueReference="48" description="Tip velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)"/>
    <Float64 name="tip.w_ddot" valueReference="49" description="Tip acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="root.M" valueReference="50" description="Root bending moment by force summation (EI w&apos;&apos;(0), positive for an upward load)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="root.Q" valueReference="51" description="Root shear force by force summation (positive for an upward load)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="root.strain" valueReference="52" description="Root bending strain (D/2) M/EI of the bottom fibre, tension positive" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="tip.relDeflection" valueReference="53" description="w(L)/L: the paper&apos;s &apos;relative deviation&apos; (its &apos;microstrains&apos; are this quantity, not surface strain)" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="q" valueReference="54" description="Modal coordinate of modes 1…10 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="w" valueReference="64" description="Deflection at the centre of strips 1…20" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)">
      <Dimension start="20"/>
    </Float64>
    <Float64 name="D" valueReference="84" description="Boom diameter: the equivalent uniform one, or the root&apos;s when tapered" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m"/>
    <Float64 name="m_L" valueReference="85" description="Mass per unit length (of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg/m"/>
    <Float64 name="I" valueReference="86" description="Area moment of inertia, skin and stringers (of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m4"/>
    <Float64 name="EI" valueReference="87" description="Flexural rigidity (of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m2"/>
    <Float64 name="t0" valueReference="88" description="Reference time L^2/sqrt(EI/m_L)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s"/>
    <Float64 name="NomegaBar" valueReference="89" description="Dimensionless blade-passage frequency N Omega t0" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="f" valueReference="90" description="Natural frequency of vertical bending modes 1…10 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz">
      <Dimension start="10"/>
    </Float64>
    <Boolean name="taper" valueReference="100" description="false: the equivalent uniform boom; true: tapered, D(x) = (1 + gamma)(D1 + (D2 - D1) x/L), the section formulas evaluated at each x" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="mass[1].m" valueReference="101" description="Concentrated mass 1 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="0"/>
    <Float64 name="mass[1].x" valueReference="102" description="Station of mass 1 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="4"/>
    <Float64 name="mass[1].J" valueReference="103" description="Rotary inertia of mass 1 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="mass[2].m" valueReference="104" description="Concentrated mass 2 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="0"/>
    <Float64 name="mass[2].x" valueReference="105" description="Station of mass 2 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="4"/>
    <Float64 name="mass[2].J" valueReference="106" description="Rotary inertia of mass 2 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="mass[3].m" valueReference="107" description="Concentrated mass 3 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="0"/>
    <Float64 name="mass[3].x" valueReference="108" description="Station of mass 3 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="4"/>
    <Float64 name="mass[3].J" valueReference="109" description="Rotary inertia of mass 3 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="mass[4].m" valueReference="110" description="Concentrated mass 4 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="0"/>
    <Float64 name="mass[4].x" valueReference="111" description="Station of mass 4 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="4"/>
    <Float64 name="mass[4].J" valueReference="112" description="Rotary inertia of mass 4 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="root.compliance" valueReference="113" description="Rotational flexibility of the root attachment, w&apos;(0) = c M(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact" declaredType="rad/(N.m)" min="0" start="0"/>
    <Float64 name="gauge[1].x" valueReference="114" description="Station of strain gauge 1, 0 &lt;= x &lt; L; left unset with a modal model file, 0.125 of its L (read back here)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.5"/>
    <Float64 name="gauge[2].x" valueReference="115" description="Station of strain gauge 2, 0 &lt;= x &lt; L; left unset with a modal model file, 0.25 of its L (read back here)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="1"/>
    <Float64 name="gauge[3].x" valueReference="116" description="Station of strain gauge 3, 0 &lt;= x &lt; L; left unset with a modal model file, 0.5 of its L (read back here)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="2"/>
    <Float64 name="gauge[4].x" valueReference="117" description="Station of strain gauge 4, 0 &lt;= x &lt; L; left unset with a modal model file, 0.75 of its L (read back here)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="3"/>
    <Float64 name="root.a_z" valueReference="118" description="Vertical acceleration of the root attachment (the fuselage&apos;s motion), up positive" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="root.alpha" valueReference="119" description="Angular (pitch) acceleration of the root attachment, positive raising the tip" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="gauge[1].M" valueReference="120" description="Bending moment at gauge 1 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="gauge[1].strain" valueReference="121" description="Bottom-fibre bending strain at gauge 1, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[2].M" valueReference="122" description="Bending moment at gauge 2 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="gauge[2].strain" valueReference="123" description="Bottom-fibre bending strain at gauge 2, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[3].M" valueReference="124" description="Bending moment at gauge 3 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="gauge[3].strain" valueReference="125" description="Bottom-fibre bending strain at gauge 3, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[4].M" valueReference="126" description="Bending moment at gauge 4 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="gauge[4].strain" valueReference="127" description="Bottom-fibre bending strain at gauge 4, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="m_total" valueReference="128" description="Mass of the boom with its concentrated masses" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg"/>
    <Float64 name="G" valueReference="129" description="Shear modulus of the boom material" causality="parameter" variability="fixed" initial="exact" declaredType="Pa (GPa)" start="27000000000"/>
    <Int32 name="nModesTorsion" valueReference="130" description="Number of torsion modes kept (1...10)" causality="parameter" variability="fixed" initial="exact" min="1" max="10" start="4"/>
    <Float64 name="mass[1].Jx" valueReference="131" description="Polar inertia of mass 1 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="mass[2].Jx" valueReference="132" description="Polar inertia of mass 2 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="mass[3].Jx" valueReference="133" description="Polar inertia of mass 3 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="mass[4].Jx" valueReference="134" description="Polar inertia of mass 4 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0" start="0"/>
    <Float64 name="root.complianceLat" valueReference="135" description="Rotational flexibility of the root attachment in yaw, v&apos;(0) = c M_lat(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact" declaredType="rad/(N.m)" min="0" start="0"/>
    <Float64 name="root.complianceTorsion" valueReference="136" description="Rotational flexibility of the root attachment in roll, phi(0) = c T(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact" declaredType="rad/(N.m)" min="0" start="0"/>
    <Float64 name="F_y" valueReference="137" description="Total lateral load on the boom (+y), spread by loadShape" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="q_y" valueReference="138" description="Lateral load per length on strips 1…20" causality="input" variability="continuous" declaredType="N/m" start="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
      <Dimension start="20"/>
    </Float64>
    <Float64 name="F_tip_y" valueReference="158" description="Lateral point force at the tip (+y): the tail rotor&apos;s thrust" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="root.a_y" valueReference="159" description="Lateral acceleration of the root attachment (+y)" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="root.alpha_lat" valueReference="160" description="Yaw acceleration of the root attachment, positive moving the tip to +y" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="T_tip" valueReference="161" description="Torque about the boom axis at the tip (tail-rotor thrust x hub height), right-handed about +x" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="t_x" valueReference="162" description="Torque per length on strips 1…20, right-handed about +x" causality="input" variability="continuous" declaredType="N.m/m" start="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
      <Dimension start="20"/>
    </Float64>
    <Float64 name="root.alpha_x" valueReference="182" description="Roll acceleration of the root attachment, positive as the twist" causality="input" variability="continuous" declaredType="rad/s2" start="0"/>
    <Float64 name="tip.v" valueReference="183" description="Lateral tip deflection v(L), +y, relative to the root" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="tip.v_dot" valueReference="184" description="Lateral tip velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)"/>
    <Float64 name="tip.v_ddot" valueReference="185" description="Lateral tip acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="v" valueReference="186" description="Lateral deflection at the centre of strips 1…20" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)">
      <Dimension start="20"/>
    </Float64>
    <Float64 name="root.Q_lat" valueReference="206" description="Lateral root shear by force summation (+y)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="root.M_lat" valueReference="207" description="Lateral root bending moment by force summation (EI v&apos;&apos;(0) when clamped)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="root.strain_lat" valueReference="208" description="Lateral root bending strain at the -y fibre, tension positive" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="tip.phi" valueReference="209" description="Tip twist, right-handed about +x, relative to the root" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="tip.phi_dot" valueReference="210" description="Tip twist rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="root.T" valueReference="211" description="Root torque by force summation, applied and inertial" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="root.tau" valueReference="212" description="Bredt shear stress in the root skin, T/(2 A delta), A = pi D^2/4" causality="output" variability="continuous" initial="calculated" declaredType="Pa"/>
    <Float64 name="root.strain_max" valueReference="213" description="Peak bending strain round the root section, sqrt(strain^2 + strain_lat^2)" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[1].strain_max" valueReference="214" description="Peak bending strain round the section at gauge 1" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[2].strain_max" valueReference="215" description="Peak bending strain round the section at gauge 2" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[3].strain_max" valueReference="216" description="Peak bending strain round the section at gauge 3" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="gauge[4].strain_max" valueReference="217" description="Peak bending strain round the section at gauge 4" causality="output" variability="continuous" initial="calculated" declaredType="m/m (µε)"/>
    <Float64 name="GJ" valueReference="218" description="Torsional rigidity G (pi/4) D^3 delta (Bredt; of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N.m2"/>
    <Float64 name="f_lat" valueReference="219" description="Natural frequency of lateral bending modes 1…10; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="f_tor" valueReference="229" description="Natural frequency of torsion modes 1…10; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="q_dot" valueReference="239" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical modes 1…10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated" declaredType="m/s">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="q_lat" valueReference="249" description="Continuous state (Model Exchange): modal coordinate of lateral modes 1…10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated" declaredType="m">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="q_lat_dot" valueReference="259" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral modes 1…10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated" declaredType="m/s">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="q_tor" valueReference="269" description="Continuous state (Model Exchange): modal coordinate of torsion modes 1…10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated" declaredType="rad">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="q_tor_dot" valueReference="279" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion modes 1…10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="der(q)" valueReference="289" description="Time derivative of q" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="54">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="der(q_dot)" valueReference="299" description="Time derivative of q_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="239">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="der(q_lat)" valueReference="309" description="Time derivative of q_lat" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="249">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="der(q_lat_dot)" valueReference="319" description="Time derivative of q_lat_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="259">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="der(q_tor)" valueReference="329" description="Time derivative of q_tor" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="269">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="der(q_tor_dot)" valueReference="339" description="Time derivative of q_tor_dot" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="279">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="time" valueReference="349" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Int32 name="initialState" valueReference="350" description="Where the run starts: 1 at rest (the paper&apos;s start), 2 static equilibrium of the loads at the start time (q = f/omega^2), 3 steady periodic response to the built-in rotor loads plus the static part of the rest (no start-up transient)" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Boolean name="tailRotor.enabled" valueReference="351" description="Add the tail rotor&apos;s thrust at the tip (+y) and its torque -height*thrust about the boom axis, integrated in closed form (RotorLoad&apos;s F_tip_y and T_tip, built in)" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Float64 name="tailRotor.thrust" valueReference="352" description="Mean tail-rotor thrust (+y): hover torque balance of the paper&apos;s class of helicopter" causality="parameter" variability="fixed" initial="exact" declaredType="N" start="2000"/>
    <Float64 name="tailRotor.f" valueReference="353" description="Tail-rotor frequency (5.7 times the main rotor&apos;s)" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="34.3"/>
    <Int32 name="tailRotor.N" valueReference="354" description="Number of tail-rotor blades (blade passage at N f)" causality="parameter" variability="fixed" initial="exact" min="1" max="16" start="2"/>
    <Float64 name="tailRotor.a1" valueReference="355" description="Vibratory thrust at the blade-passage frequency, relative to the mean" causality="parameter" variability="fixed" initial="exact" start="0.1"/>
    <Float64 name="tailRotor.a2" valueReference="356" description="Vibratory thrust at twice the blade-passage frequency, relative to the mean" causality="parameter" variability="fixed" initial="exact" start="0.03"/>
    <Float64 name="tailRotor.phase" valueReference="357" description="Phase of the blade passage at t = 0" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="0"/>
    <Float64 name="tailRotor.height" valueReference="358" description="Hub height above the boom axis: the thrust&apos;s arm about it" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="1.2"/>
    <Float64 name="mass[1].y" valueReference="359" description="Lateral (+y) offset of mass 1&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[1].z" valueReference="360" description="Vertical (+z up) offset of mass 1&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[2].y" valueReference="361" description="Lateral (+y) offset of mass 2&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[2].z" valueReference="362" description="Vertical (+z up) offset of mass 2&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[3].y" valueReference="363" description="Lateral (+y) offset of mass 3&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[3].z" valueReference="364" description="Vertical (+z up) offset of mass 3&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[4].y" valueReference="365" description="Lateral (+y) offset of mass 4&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="mass[4].z" valueReference="366" description="Vertical (+z up) offset of mass 4&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="zeta_vert" valueReference="367" description="Damping ratio of vertical bending modes 1…10, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact" min="-1" start="-1 -1 -1 -1 -1 -1 -1 -1 -1 -1">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="zeta_lat" valueReference="377" description="Damping ratio of lateral bending modes 1…10, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact" min="-1" start="-1 -1 -1 -1 -1 -1 -1 -1 -1 -1">
      <Dimension start="10"/>
    </Float64>
    <Float64 name="zeta_tor" valueReference="387" description="Damping ratio of torsion modes 1…10, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact" min="-1" start="-1 -1 -1 -1 -1 -1 -1 -1 -1 -1">
      <Dimension start="10"/>
    </Float64>
    <String name="modes.file" valueReference="397" description="Modal model file (tailboom-modes JSON, docs/modes-file.md): a path, or a name in the FMU&apos;s resources folder; empty: the parametric boom. With a file, the structure parameters (geometry, material, masses, root compliances, mode counts) have no effect" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="w_dot" valueReference="398" description="Vertical velocity at the centre of strips 1…20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)">
      <Dimension start="20"/>
    </Float64>
    <Float64 name="v_dot" valueReference="418" description="Lateral velocity at the centre of strips 1…20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)">
      <Dimension start="20"/>
    </Float64>
    <String name="loads.file" valueReference="438" description="Periodic load file (CSV of sectional loads by azimuth and station, docs/loads-file.md): a path, or a name in the FMU&apos;s resources folder; empty: none. Its azimuth is the main rotor&apos;s (rotor.f, rotor.phase, rotor.N), whether or not rotor.enabled; each harmonic integrated exactly" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="loads.scale" valueReference="439" description="Every value of loads.file times this (a CFD run moved to another dynamic pressure: q_inf new / q_inf of the run)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="loads.harmonics" valueReference="440" description="Harmonics of loads.file kept: the mean and the first K of its period; 0: every one the table resolves" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="0"/>
    <Int32 name="loads.period" valueReference="441" description="What the rows of loads.file cover: 0 as the file&apos;s header line `# period = ...` says (it must then have one), 1 one revolution of the main rotor (azimuth over 360 deg), 2 one blade passage (over 360/rotor.N deg); a header naming another period is refused" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="47" dependencies="54"/>
    <Output valueReference="48" dependencies="239"/>
    <Output valueReference="49" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="50" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="51" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="52" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="53" dependencies="54"/>
    <Output valueReference="54" dependencies="54"/>
    <Output valueReference="64" dependencies="54"/>
    <Output valueReference="120" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="121" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="122" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="123" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="124" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="125" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="126" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="127" dependencies="25 26 46 54 118 119 239"/>
    <Output valueReference="183" dependencies="249"/>
    <Output valueReference="184" dependencies="259"/>
    <Output valueReference="185" dependencies="137 138 158 159 160 249 259"/>
    <Output valueReference="186" dependencies="249"/>
    <Output valueReference="206" dependencies="137 138 158 159 160 249 259"/>
    <Output valueReference="207" dependencies="137 138 158 159 160 249 259"/>
    <Output valueReference="208" dependencies="137 138 158 159 160 249 259"/>
    <Output valueReference="209" dependencies="269"/>
    <Output valueReference="210" dependencies="279"/>
    <Output valueReference="211" dependencies="161 162 182 269 279"/>
    <Output valueReference="212" dependencies="161 162 182 269 279"/>
    <Output valueReference="213" dependencies="25 26 46 54 118 119 137 138 158 159 160 239 249 259"/>
    <Output valueReference="214" dependencies="25 26 46 54 118 119 137 138 158 159 160 239 249 259"/>
    <Output valueReference="215" dependencies="25 26 46 54 118 119 137 138 158 159 160 239 249 259"/>
    <Output valueReference="216" dependencies="25 26 46 54 118 119 137 138 158 159 160 239 249 259"/>
    <Output valueReference="217" dependencies="25 26 46 54 118 119 137 138 158 159 160 239 249 259"/>
    <Output valueReference="398" dependencies="239"/>
    <Output valueReference="418" dependencies="259"/>
    <ContinuousStateDerivative valueReference="289" dependencies="239"/>
    <ContinuousStateDerivative valueReference="299" dependencies="25 26 46 54 118 119 239"/>
    <ContinuousStateDerivative valueReference="309" dependencies="259"/>
    <ContinuousStateDerivative valueReference="319" dependencies="137 138 158 159 160 249 259"/>
    <ContinuousStateDerivative valueReference="329" dependencies="279"/>
    <ContinuousStateDerivative valueReference="339" dependencies="161 162 182 269 279"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="50" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="51" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="52" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="53" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="54" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="84" dependencies="1 2 10 100 397"/>
    <InitialUnknown valueReference="85" dependencies="1 2 3 4 5 6 7 9 10 11 100 397"/>
    <InitialUnknown valueReference="86" dependencies="1 2 3 4 5 6 10 11 100 397"/>
    <InitialUnknown valueReference="87" dependencies="1 2 3 4 5 6 8 10 11 100 397"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 100 397"/>
    <InitialUnknown valueReference="89" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 19 20 100 397"/>
    <InitialUnknown valueReference="90" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 100 101 102 103 104 105 106 107 108 109 110 111 112 113 359 360 361 362 363 364 365 366 397"/>
    <InitialUnknown valueReference="120" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="121" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="122" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="123" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="124" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="125" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="126" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="127" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="128" dependencies="0 1 2 3 4 5 6 7 9 10 11 100 101 104 107 110 359 360 361 362 363 364 365 366 397"/>
    <InitialUnknown valueReference="183" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="184" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="185" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="186" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="206" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="207" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="208" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="209" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="210" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="211" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="212" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="213" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="214" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="215" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="216" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="217" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="218" dependencies="1 2 3 10 100 129 397"/>
    <InitialUnknown valueReference="219" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 100 101 102 103 104 105 106 107 108 109 110 111 112 135 359 360 361 362 363 364 365 366 397"/>
    <InitialUnknown valueReference="229" dependencies="0 1 2 3 4 5 6 7 9 10 11 100 102 105 108 111 129 130 131 132 133 134 136 359 360 361 362 363 364 365 366 397"/>
    <InitialUnknown valueReference="239" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="249" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="259" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="269" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="279" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="289" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="299" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="309" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="319" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="329" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="339" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 102 105 108 111 129 130 131 132 133 134 136 161 162 182 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="398" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 25 26 46 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 350 359 360 361 362 363 364 365 366 397 438 439 440"/>
    <InitialUnknown valueReference="418" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 19 20 24 100 101 102 103 104 105 106 107 108 109 110 111 112 114 115 116 117 135 137 138 158 159 160 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 397 438 439 440"/>
  </ModelStructure>
</fmiModelDescription>
