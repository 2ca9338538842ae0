<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TailBoom" guid="{452e9679-6ca2-c50f-2112-7bf7d306255a}" description="Helicopter tail-boom vibrations: modal Euler-Bernoulli beam in vertical and lateral bending and in torsion (Batrakov et al. 2017, with taper, concentrated masses, a flexible root and a moving fuselage), exact modal integration" version="0.1.0" generationTool="tailboom 0.1.0 (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TailBoom" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="TailBoom" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <LogCategories>
    <Category name="logEvents" description="Mode changes, parameter summaries and other events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Rejected calls and arguments: the variable and value"/>
    <Category name="logStatusFatal" description="Internal failures; the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.0004611950486099582"/>
  <ModelVariables>
    <ScalarVariable name="L" valueReference="0" description="Boom length (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="D1" valueReference="1" description="Boom diameter at the fuselage (clamped) end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.546"/>
    </ScalarVariable>
    <ScalarVariable name="D2" valueReference="2" description="Boom diameter at the free end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.346"/>
    </ScalarVariable>
    <ScalarVariable name="delta" valueReference="3" description="Skin (wall) thickness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s" valueReference="4" description="Stringer thickness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="L_s" valueReference="5" description="Stringer (flange) length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="N_s" valueReference="6" description="Number of stringers" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="rho_b" valueReference="7" description="Boom material density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="8" description="Young&apos;s modulus of the boom material" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" start="72000000000"/>
    </ScalarVariable>
    <ScalarVariable name="m_c" valueReference="9" description="Mass of internal equipment per unit length (paper section 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="10" description="Equivalent-diameter parameter: D = (D1 + D2)/2 (1 + gamma) (Table 3)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="paperSection" valueReference="11" description="true: the paper&apos;s section formulas as printed (2 pi delta D, (D - delta)^4); false: standard thin wall (pi delta D, (D - 2 delta)^4)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="paperRoots" valueReference="12" description="true: the paper&apos;s rounded eigenvalues 1.875, 4.694, 7.855, (2n-1)pi/2; false: exact roots of cos a cosh a = -1" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="nModes" valueReference="13" description="Number of cantilever modes kept (1...10)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="14" description="Modal damping ratio of every mode, in [0, 1)" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_inf" valueReference="15" description="Free-stream dynamic pressure of the rotor load (0.5 rho V^2, V = 0.15 * 0.64 * 340.3 m/s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" start="653.7"/>
    </ScalarVariable>
    <ScalarVariable name="S_F" valueReference="16" description="Fuselage reference area of the rotor load" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m2" start="4.269"/>
    </ScalarVariable>
    <ScalarVariable name="loadShape" valueReference="17" description="How F_z is spread along the boom: 1 half-sine pi/2 sin(pi x/L) (paper), 2 uniform" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.enabled" valueReference="18" description="Add the paper&apos;s built-in rotor load q_inf S_F/L c_F(t, x) (eq. 2, section 5)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.f" valueReference="19" description="Main rotor frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="6.023"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.N" valueReference="20" description="Number of main rotor blades N (harmonic and exponent of eq. 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.alpha1" valueReference="21" description="alpha1 of eq. 2 (load scale)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0189"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.alpha2" valueReference="22" description="alpha2 of eq. 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.329"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.alpha3" valueReference="23" description="alpha3 of eq. 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.7891"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.phase" valueReference="24" description="Phase of eq. 2 (the paper&apos;s gamma = 0.15 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="F_z" valueReference="25" description="Total vertical load on the boom (up positive), spread by loadShape" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[1]" valueReference="26" description="Vertical load per length on strip 1 of 20, x in [0L/20, 1L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[2]" valueReference="27" description="Vertical load per length on strip 2 of 20, x in [1L/20, 2L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[3]" valueReference="28" description="Vertical load per length on strip 3 of 20, x in [2L/20, 3L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[4]" valueReference="29" description="Vertical load per length on strip 4 of 20, x in [3L/20, 4L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[5]" valueReference="30" description="Vertical load per length on strip 5 of 20, x in [4L/20, 5L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[6]" valueReference="31" description="Vertical load per length on strip 6 of 20, x in [5L/20, 6L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[7]" valueReference="32" description="Vertical load per length on strip 7 of 20, x in [6L/20, 7L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[8]" valueReference="33" description="Vertical load per length on strip 8 of 20, x in [7L/20, 8L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[9]" valueReference="34" description="Vertical load per length on strip 9 of 20, x in [8L/20, 9L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[10]" valueReference="35" description="Vertical load per length on strip 10 of 20, x in [9L/20, 10L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[11]" valueReference="36" description="Vertical load per length on strip 11 of 20, x in [10L/20, 11L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[12]" valueReference="37" description="Vertical load per length on strip 12 of 20, x in [11L/20, 12L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[13]" valueReference="38" description="Vertical load per length on strip 13 of 20, x in [12L/20, 13L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[14]" valueReference="39" description="Vertical load per length on strip 14 of 20, x in [13L/20, 14L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[15]" valueReference="40" description="Vertical load per length on strip 15 of 20, x in [14L/20, 15L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[16]" valueReference="41" description="Vertical load per length on strip 16 of 20, x in [15L/20, 16L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[17]" valueReference="42" description="Vertical load per length on strip 17 of 20, x in [16L/20, 17L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[18]" valueReference="43" description="Vertical load per length on strip 18 of 20, x in [17L/20, 18L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[19]" valueReference="44" description="Vertical load per length on strip 19 of 20, x in [18L/20, 19L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_z[20]" valueReference="45" description="Vertical load per length on strip 20 of 20, x in [19L/20, 20L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tip_z" valueReference="46" description="Vertical point force at the boom tip (up positive)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip.w" valueReference="47" description="Tip deflection w(L), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tip.w_dot" valueReference="48" description="Tip velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tip.w_ddot" valueReference="49" description="Tip acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="root.M" valueReference="50" description="Root bending moment by force summation (EI w&apos;&apos;(0), positive for an upward load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.Q" valueReference="51" description="Root shear force by force summation (positive for an upward load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.strain" valueReference="52" description="Root bending strain (D/2) M/EI of the bottom fibre, tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="tip.relDeflection" valueReference="53" description="w(L)/L: the paper&apos;s &apos;relative deviation&apos; (its &apos;microstrains&apos; are this quantity, not surface strain)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="54" description="Modal coordinate of mode 1 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="55" description="Modal coordinate of mode 2 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="56" description="Modal coordinate of mode 3 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="57" description="Modal coordinate of mode 4 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="58" description="Modal coordinate of mode 5 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="59" description="Modal coordinate of mode 6 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="60" description="Modal coordinate of mode 7 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="61" description="Modal coordinate of mode 8 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="62" description="Modal coordinate of mode 9 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[10]" valueReference="63" description="Modal coordinate of mode 10 (0 beyond nModes)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="64" description="Deflection at the centre of strip 1 of 20, x = 1L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="65" description="Deflection at the centre of strip 2 of 20, x = 3L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="66" description="Deflection at the centre of strip 3 of 20, x = 5L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[4]" valueReference="67" description="Deflection at the centre of strip 4 of 20, x = 7L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[5]" valueReference="68" description="Deflection at the centre of strip 5 of 20, x = 9L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[6]" valueReference="69" description="Deflection at the centre of strip 6 of 20, x = 11L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[7]" valueReference="70" description="Deflection at the centre of strip 7 of 20, x = 13L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[8]" valueReference="71" description="Deflection at the centre of strip 8 of 20, x = 15L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[9]" valueReference="72" description="Deflection at the centre of strip 9 of 20, x = 17L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[10]" valueReference="73" description="Deflection at the centre of strip 10 of 20, x = 19L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[11]" valueReference="74" description="Deflection at the centre of strip 11 of 20, x = 21L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[12]" valueReference="75" description="Deflection at the centre of strip 12 of 20, x = 23L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[13]" valueReference="76" description="Deflection at the centre of strip 13 of 20, x = 25L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[14]" valueReference="77" description="Deflection at the centre of strip 14 of 20, x = 27L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[15]" valueReference="78" description="Deflection at the centre of strip 15 of 20, x = 29L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[16]" valueReference="79" description="Deflection at the centre of strip 16 of 20, x = 31L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[17]" valueReference="80" description="Deflection at the centre of strip 17 of 20, x = 33L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[18]" valueReference="81" description="Deflection at the centre of strip 18 of 20, x = 35L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[19]" valueReference="82" description="Deflection at the centre of strip 19 of 20, x = 37L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="w[20]" valueReference="83" description="Deflection at the centre of strip 20 of 20, x = 39L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="84" description="Boom diameter: the equivalent uniform one, or the root&apos;s when tapered" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="m_L" valueReference="85" description="Mass per unit length (of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <ScalarVariable name="I" valueReference="86" description="Area moment of inertia, skin and stringers (of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m4"/>
    </ScalarVariable>
    <ScalarVariable name="EI" valueReference="87" description="Flexural rigidity (of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m2"/>
    </ScalarVariable>
    <ScalarVariable name="t0" valueReference="88" description="Reference time L^2/sqrt(EI/m_L)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="NomegaBar" valueReference="89" description="Dimensionless blade-passage frequency N Omega t0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="90" description="Natural frequency of vertical bending mode 1 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="91" description="Natural frequency of vertical bending mode 2 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="92" description="Natural frequency of vertical bending mode 3 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="93" description="Natural frequency of vertical bending mode 4 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="94" description="Natural frequency of vertical bending mode 5 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="95" description="Natural frequency of vertical bending mode 6 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[7]" valueReference="96" description="Natural frequency of vertical bending mode 7 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[8]" valueReference="97" description="Natural frequency of vertical bending mode 8 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[9]" valueReference="98" description="Natural frequency of vertical bending mode 9 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[10]" valueReference="99" description="Natural frequency of vertical bending mode 10 (closed form, or numerical for a tapered, loaded or flexibly held boom); with masses off the axis a mode counts here when its largest share of kinetic energy is in w (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="taper" valueReference="100" description="false: the equivalent uniform boom; true: tapered, D(x) = (1 + gamma)(D1 + (D2 - D1) x/L), the section formulas evaluated at each x" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].m" valueReference="101" description="Concentrated mass 1 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].x" valueReference="102" description="Station of mass 1 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].J" valueReference="103" description="Rotary inertia of mass 1 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].m" valueReference="104" description="Concentrated mass 2 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].x" valueReference="105" description="Station of mass 2 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].J" valueReference="106" description="Rotary inertia of mass 2 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].m" valueReference="107" description="Concentrated mass 3 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].x" valueReference="108" description="Station of mass 3 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].J" valueReference="109" description="Rotary inertia of mass 3 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].m" valueReference="110" description="Concentrated mass 4 (tail rotor, gearbox, fin...), on the boom axis or offset by y, z; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].x" valueReference="111" description="Station of mass 4 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].J" valueReference="112" description="Rotary inertia of mass 4 about the bending axes through its own centre of gravity (it resists the slopes w&apos;, v&apos;); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.compliance" valueReference="113" description="Rotational flexibility of the root attachment, w&apos;(0) = c M(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m)" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].x" valueReference="114" description="Station of strain gauge 1, 0 &lt;= x &lt; L; left unset with a modal model file, 0.125 of its L (read back here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].x" valueReference="115" description="Station of strain gauge 2, 0 &lt;= x &lt; L; left unset with a modal model file, 0.25 of its L (read back here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].x" valueReference="116" description="Station of strain gauge 3, 0 &lt;= x &lt; L; left unset with a modal model file, 0.5 of its L (read back here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].x" valueReference="117" description="Station of strain gauge 4, 0 &lt;= x &lt; L; left unset with a modal model file, 0.75 of its L (read back here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="root.a_z" valueReference="118" description="Vertical acceleration of the root attachment (the fuselage&apos;s motion), up positive" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.alpha" valueReference="119" description="Angular (pitch) acceleration of the root attachment, positive raising the tip" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].M" valueReference="120" description="Bending moment at gauge 1 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].strain" valueReference="121" description="Bottom-fibre bending strain at gauge 1, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].M" valueReference="122" description="Bending moment at gauge 2 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].strain" valueReference="123" description="Bottom-fibre bending strain at gauge 2, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].M" valueReference="124" description="Bending moment at gauge 3 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].strain" valueReference="125" description="Bottom-fibre bending strain at gauge 3, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].M" valueReference="126" description="Bending moment at gauge 4 by force summation over the boom outboard of it" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].strain" valueReference="127" description="Bottom-fibre bending strain at gauge 4, (D(x)/2) M/EI(x), tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="m_total" valueReference="128" description="Mass of the boom with its concentrated masses" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="G" valueReference="129" description="Shear modulus of the boom material" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" start="27000000000"/>
    </ScalarVariable>
    <ScalarVariable name="nModesTorsion" valueReference="130" description="Number of torsion modes kept (1...10)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].Jx" valueReference="131" description="Polar inertia of mass 1 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].Jx" valueReference="132" description="Polar inertia of mass 2 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].Jx" valueReference="133" description="Polar inertia of mass 3 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].Jx" valueReference="134" description="Polar inertia of mass 4 about the x axis through its own centre of gravity (it resists the twist); the model adds its offset&apos;s parallel-axis terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.complianceLat" valueReference="135" description="Rotational flexibility of the root attachment in yaw, v&apos;(0) = c M_lat(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m)" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.complianceTorsion" valueReference="136" description="Rotational flexibility of the root attachment in roll, phi(0) = c T(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m)" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_y" valueReference="137" description="Total lateral load on the boom (+y), spread by loadShape" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[1]" valueReference="138" description="Lateral load per length on strip 1 of 20, x in [0L/20, 1L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[2]" valueReference="139" description="Lateral load per length on strip 2 of 20, x in [1L/20, 2L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[3]" valueReference="140" description="Lateral load per length on strip 3 of 20, x in [2L/20, 3L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[4]" valueReference="141" description="Lateral load per length on strip 4 of 20, x in [3L/20, 4L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[5]" valueReference="142" description="Lateral load per length on strip 5 of 20, x in [4L/20, 5L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[6]" valueReference="143" description="Lateral load per length on strip 6 of 20, x in [5L/20, 6L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[7]" valueReference="144" description="Lateral load per length on strip 7 of 20, x in [6L/20, 7L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[8]" valueReference="145" description="Lateral load per length on strip 8 of 20, x in [7L/20, 8L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[9]" valueReference="146" description="Lateral load per length on strip 9 of 20, x in [8L/20, 9L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[10]" valueReference="147" description="Lateral load per length on strip 10 of 20, x in [9L/20, 10L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[11]" valueReference="148" description="Lateral load per length on strip 11 of 20, x in [10L/20, 11L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[12]" valueReference="149" description="Lateral load per length on strip 12 of 20, x in [11L/20, 12L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[13]" valueReference="150" description="Lateral load per length on strip 13 of 20, x in [12L/20, 13L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[14]" valueReference="151" description="Lateral load per length on strip 14 of 20, x in [13L/20, 14L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[15]" valueReference="152" description="Lateral load per length on strip 15 of 20, x in [14L/20, 15L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[16]" valueReference="153" description="Lateral load per length on strip 16 of 20, x in [15L/20, 16L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[17]" valueReference="154" description="Lateral load per length on strip 17 of 20, x in [16L/20, 17L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[18]" valueReference="155" description="Lateral load per length on strip 18 of 20, x in [17L/20, 18L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[19]" valueReference="156" description="Lateral load per length on strip 19 of 20, x in [18L/20, 19L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_y[20]" valueReference="157" description="Lateral load per length on strip 20 of 20, x in [19L/20, 20L/20]" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tip_y" valueReference="158" description="Lateral point force at the tip (+y): the tail rotor&apos;s thrust" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.a_y" valueReference="159" description="Lateral acceleration of the root attachment (+y)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.alpha_lat" valueReference="160" description="Yaw acceleration of the root attachment, positive moving the tip to +y" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_tip" valueReference="161" description="Torque about the boom axis at the tip (tail-rotor thrust x hub height), right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[1]" valueReference="162" description="Torque per length on strip 1 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[2]" valueReference="163" description="Torque per length on strip 2 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[3]" valueReference="164" description="Torque per length on strip 3 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[4]" valueReference="165" description="Torque per length on strip 4 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[5]" valueReference="166" description="Torque per length on strip 5 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[6]" valueReference="167" description="Torque per length on strip 6 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[7]" valueReference="168" description="Torque per length on strip 7 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[8]" valueReference="169" description="Torque per length on strip 8 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[9]" valueReference="170" description="Torque per length on strip 9 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[10]" valueReference="171" description="Torque per length on strip 10 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[11]" valueReference="172" description="Torque per length on strip 11 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[12]" valueReference="173" description="Torque per length on strip 12 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[13]" valueReference="174" description="Torque per length on strip 13 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[14]" valueReference="175" description="Torque per length on strip 14 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[15]" valueReference="176" description="Torque per length on strip 15 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[16]" valueReference="177" description="Torque per length on strip 16 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[17]" valueReference="178" description="Torque per length on strip 17 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[18]" valueReference="179" description="Torque per length on strip 18 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[19]" valueReference="180" description="Torque per length on strip 19 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t_x[20]" valueReference="181" description="Torque per length on strip 20 of 20, right-handed about +x" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.alpha_x" valueReference="182" description="Roll acceleration of the root attachment, positive as the twist" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip.v" valueReference="183" description="Lateral tip deflection v(L), +y, relative to the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tip.v_dot" valueReference="184" description="Lateral tip velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tip.v_ddot" valueReference="185" description="Lateral tip acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="186" description="Lateral deflection at the centre of strip 1 of 20, x = 1L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="187" description="Lateral deflection at the centre of strip 2 of 20, x = 3L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="188" description="Lateral deflection at the centre of strip 3 of 20, x = 5L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[4]" valueReference="189" description="Lateral deflection at the centre of strip 4 of 20, x = 7L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[5]" valueReference="190" description="Lateral deflection at the centre of strip 5 of 20, x = 9L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[6]" valueReference="191" description="Lateral deflection at the centre of strip 6 of 20, x = 11L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[7]" valueReference="192" description="Lateral deflection at the centre of strip 7 of 20, x = 13L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[8]" valueReference="193" description="Lateral deflection at the centre of strip 8 of 20, x = 15L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[9]" valueReference="194" description="Lateral deflection at the centre of strip 9 of 20, x = 17L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[10]" valueReference="195" description="Lateral deflection at the centre of strip 10 of 20, x = 19L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[11]" valueReference="196" description="Lateral deflection at the centre of strip 11 of 20, x = 21L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[12]" valueReference="197" description="Lateral deflection at the centre of strip 12 of 20, x = 23L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[13]" valueReference="198" description="Lateral deflection at the centre of strip 13 of 20, x = 25L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[14]" valueReference="199" description="Lateral deflection at the centre of strip 14 of 20, x = 27L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[15]" valueReference="200" description="Lateral deflection at the centre of strip 15 of 20, x = 29L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[16]" valueReference="201" description="Lateral deflection at the centre of strip 16 of 20, x = 31L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[17]" valueReference="202" description="Lateral deflection at the centre of strip 17 of 20, x = 33L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[18]" valueReference="203" description="Lateral deflection at the centre of strip 18 of 20, x = 35L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[19]" valueReference="204" description="Lateral deflection at the centre of strip 19 of 20, x = 37L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v[20]" valueReference="205" description="Lateral deflection at the centre of strip 20 of 20, x = 39L/40" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="root.Q_lat" valueReference="206" description="Lateral root shear by force summation (+y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.M_lat" valueReference="207" description="Lateral root bending moment by force summation (EI v&apos;&apos;(0) when clamped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.strain_lat" valueReference="208" description="Lateral root bending strain at the -y fibre, tension positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="tip.phi" valueReference="209" description="Tip twist, right-handed about +x, relative to the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tip.phi_dot" valueReference="210" description="Tip twist rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="root.T" valueReference="211" description="Root torque by force summation, applied and inertial" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.tau" valueReference="212" description="Bredt shear stress in the root skin, T/(2 A delta), A = pi D^2/4" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="root.strain_max" valueReference="213" description="Peak bending strain round the root section, sqrt(strain^2 + strain_lat^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].strain_max" valueReference="214" description="Peak bending strain round the section at gauge 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].strain_max" valueReference="215" description="Peak bending strain round the section at gauge 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].strain_max" valueReference="216" description="Peak bending strain round the section at gauge 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].strain_max" valueReference="217" description="Peak bending strain round the section at gauge 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/m" displayUnit="µε"/>
    </ScalarVariable>
    <ScalarVariable name="GJ" valueReference="218" description="Torsional rigidity G (pi/4) D^3 delta (Bredt; of the root section when tapered)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m2"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[1]" valueReference="219" description="Natural frequency of lateral bending mode 1; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[2]" valueReference="220" description="Natural frequency of lateral bending mode 2; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[3]" valueReference="221" description="Natural frequency of lateral bending mode 3; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[4]" valueReference="222" description="Natural frequency of lateral bending mode 4; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[5]" valueReference="223" description="Natural frequency of lateral bending mode 5; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[6]" valueReference="224" description="Natural frequency of lateral bending mode 6; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[7]" valueReference="225" description="Natural frequency of lateral bending mode 7; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[8]" valueReference="226" description="Natural frequency of lateral bending mode 8; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[9]" valueReference="227" description="Natural frequency of lateral bending mode 9; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_lat[10]" valueReference="228" description="Natural frequency of lateral bending mode 10; with masses off the axis a mode counts here when its largest share of kinetic energy is in v (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[1]" valueReference="229" description="Natural frequency of torsion mode 1; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[2]" valueReference="230" description="Natural frequency of torsion mode 2; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[3]" valueReference="231" description="Natural frequency of torsion mode 3; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[4]" valueReference="232" description="Natural frequency of torsion mode 4; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[5]" valueReference="233" description="Natural frequency of torsion mode 5; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[6]" valueReference="234" description="Natural frequency of torsion mode 6; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[7]" valueReference="235" description="Natural frequency of torsion mode 7; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[8]" valueReference="236" description="Natural frequency of torsion mode 8; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[9]" valueReference="237" description="Natural frequency of torsion mode 9; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_tor[10]" valueReference="238" description="Natural frequency of torsion mode 10; with masses off the axis a mode counts here when its largest share of kinetic energy is in phi (the initialisation log lists each mode&apos;s shares in w, v and phi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[1]" valueReference="239" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 1 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[2]" valueReference="240" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 2 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[3]" valueReference="241" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 3 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[4]" valueReference="242" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 4 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[5]" valueReference="243" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 5 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[6]" valueReference="244" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 6 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[7]" valueReference="245" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 7 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[8]" valueReference="246" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 8 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[9]" valueReference="247" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 9 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot[10]" valueReference="248" description="Continuous state (Model Exchange): rate of the modal coordinate of vertical mode 10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[1]" valueReference="249" description="Continuous state (Model Exchange): modal coordinate of lateral mode 1 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[2]" valueReference="250" description="Continuous state (Model Exchange): modal coordinate of lateral mode 2 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[3]" valueReference="251" description="Continuous state (Model Exchange): modal coordinate of lateral mode 3 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[4]" valueReference="252" description="Continuous state (Model Exchange): modal coordinate of lateral mode 4 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[5]" valueReference="253" description="Continuous state (Model Exchange): modal coordinate of lateral mode 5 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[6]" valueReference="254" description="Continuous state (Model Exchange): modal coordinate of lateral mode 6 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[7]" valueReference="255" description="Continuous state (Model Exchange): modal coordinate of lateral mode 7 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[8]" valueReference="256" description="Continuous state (Model Exchange): modal coordinate of lateral mode 8 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[9]" valueReference="257" description="Continuous state (Model Exchange): modal coordinate of lateral mode 9 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat[10]" valueReference="258" description="Continuous state (Model Exchange): modal coordinate of lateral mode 10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[1]" valueReference="259" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 1 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[2]" valueReference="260" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 2 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[3]" valueReference="261" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 3 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[4]" valueReference="262" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 4 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[5]" valueReference="263" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 5 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[6]" valueReference="264" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 6 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[7]" valueReference="265" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 7 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[8]" valueReference="266" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 8 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[9]" valueReference="267" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 9 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_lat_dot[10]" valueReference="268" description="Continuous state (Model Exchange): rate of the modal coordinate of lateral mode 10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[1]" valueReference="269" description="Continuous state (Model Exchange): modal coordinate of torsion mode 1 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[2]" valueReference="270" description="Continuous state (Model Exchange): modal coordinate of torsion mode 2 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[3]" valueReference="271" description="Continuous state (Model Exchange): modal coordinate of torsion mode 3 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[4]" valueReference="272" description="Continuous state (Model Exchange): modal coordinate of torsion mode 4 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[5]" valueReference="273" description="Continuous state (Model Exchange): modal coordinate of torsion mode 5 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[6]" valueReference="274" description="Continuous state (Model Exchange): modal coordinate of torsion mode 6 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[7]" valueReference="275" description="Continuous state (Model Exchange): modal coordinate of torsion mode 7 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[8]" valueReference="276" description="Continuous state (Model Exchange): modal coordinate of torsion mode 8 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[9]" valueReference="277" description="Continuous state (Model Exchange): modal coordinate of torsion mode 9 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor[10]" valueReference="278" description="Continuous state (Model Exchange): modal coordinate of torsion mode 10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[1]" valueReference="279" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 1 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[2]" valueReference="280" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 2 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[3]" valueReference="281" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 3 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[4]" valueReference="282" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 4 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[5]" valueReference="283" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 5 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[6]" valueReference="284" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 6 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[7]" valueReference="285" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 7 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[8]" valueReference="286" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 8 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[9]" valueReference="287" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 9 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_tor_dot[10]" valueReference="288" description="Continuous state (Model Exchange): rate of the modal coordinate of torsion mode 10 (0 beyond the modes kept)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[1])" valueReference="289" description="Time derivative of q[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[2])" valueReference="290" description="Time derivative of q[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[3])" valueReference="291" description="Time derivative of q[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[4])" valueReference="292" description="Time derivative of q[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[5])" valueReference="293" description="Time derivative of q[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[6])" valueReference="294" description="Time derivative of q[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="60"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[7])" valueReference="295" description="Time derivative of q[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[8])" valueReference="296" description="Time derivative of q[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="62"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[9])" valueReference="297" description="Time derivative of q[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="63"/>
    </ScalarVariable>
    <ScalarVariable name="der(q[10])" valueReference="298" description="Time derivative of q[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[1])" valueReference="299" description="Time derivative of q_dot[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="240"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[2])" valueReference="300" description="Time derivative of q_dot[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="241"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[3])" valueReference="301" description="Time derivative of q_dot[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="242"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[4])" valueReference="302" description="Time derivative of q_dot[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="243"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[5])" valueReference="303" description="Time derivative of q_dot[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="244"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[6])" valueReference="304" description="Time derivative of q_dot[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="245"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[7])" valueReference="305" description="Time derivative of q_dot[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="246"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[8])" valueReference="306" description="Time derivative of q_dot[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="247"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[9])" valueReference="307" description="Time derivative of q_dot[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="248"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot[10])" valueReference="308" description="Time derivative of q_dot[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="249"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[1])" valueReference="309" description="Time derivative of q_lat[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="250"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[2])" valueReference="310" description="Time derivative of q_lat[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="251"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[3])" valueReference="311" description="Time derivative of q_lat[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="252"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[4])" valueReference="312" description="Time derivative of q_lat[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="253"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[5])" valueReference="313" description="Time derivative of q_lat[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="254"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[6])" valueReference="314" description="Time derivative of q_lat[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="255"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[7])" valueReference="315" description="Time derivative of q_lat[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="256"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[8])" valueReference="316" description="Time derivative of q_lat[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="257"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[9])" valueReference="317" description="Time derivative of q_lat[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="258"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat[10])" valueReference="318" description="Time derivative of q_lat[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="259"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[1])" valueReference="319" description="Time derivative of q_lat_dot[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="260"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[2])" valueReference="320" description="Time derivative of q_lat_dot[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="261"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[3])" valueReference="321" description="Time derivative of q_lat_dot[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="262"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[4])" valueReference="322" description="Time derivative of q_lat_dot[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="263"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[5])" valueReference="323" description="Time derivative of q_lat_dot[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="264"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[6])" valueReference="324" description="Time derivative of q_lat_dot[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="265"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[7])" valueReference="325" description="Time derivative of q_lat_dot[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="266"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[8])" valueReference="326" description="Time derivative of q_lat_dot[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="267"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[9])" valueReference="327" description="Time derivative of q_lat_dot[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="268"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_lat_dot[10])" valueReference="328" description="Time derivative of q_lat_dot[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="269"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[1])" valueReference="329" description="Time derivative of q_tor[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="270"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[2])" valueReference="330" description="Time derivative of q_tor[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="271"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[3])" valueReference="331" description="Time derivative of q_tor[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="272"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[4])" valueReference="332" description="Time derivative of q_tor[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="273"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[5])" valueReference="333" description="Time derivative of q_tor[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="274"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[6])" valueReference="334" description="Time derivative of q_tor[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="275"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[7])" valueReference="335" description="Time derivative of q_tor[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="276"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[8])" valueReference="336" description="Time derivative of q_tor[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="277"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[9])" valueReference="337" description="Time derivative of q_tor[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="278"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor[10])" valueReference="338" description="Time derivative of q_tor[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="279"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[1])" valueReference="339" description="Time derivative of q_tor_dot[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="280"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[2])" valueReference="340" description="Time derivative of q_tor_dot[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="281"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[3])" valueReference="341" description="Time derivative of q_tor_dot[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="282"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[4])" valueReference="342" description="Time derivative of q_tor_dot[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="283"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[5])" valueReference="343" description="Time derivative of q_tor_dot[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="284"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[6])" valueReference="344" description="Time derivative of q_tor_dot[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="285"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[7])" valueReference="345" description="Time derivative of q_tor_dot[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="286"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[8])" valueReference="346" description="Time derivative of q_tor_dot[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="287"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[9])" valueReference="347" description="Time derivative of q_tor_dot[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="288"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_tor_dot[10])" valueReference="348" description="Time derivative of q_tor_dot[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="289"/>
    </ScalarVariable>
    <ScalarVariable name="time" valueReference="349" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="initialState" valueReference="350" description="Where the run starts: 1 at rest (the paper&apos;s start), 2 static equilibrium of the loads at the start time (q = f/omega^2), 3 steady periodic response to the built-in rotor loads plus the static part of the rest (no start-up transient)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.enabled" valueReference="351" description="Add the tail rotor&apos;s thrust at the tip (+y) and its torque -height*thrust about the boom axis, integrated in closed form (RotorLoad&apos;s F_tip_y and T_tip, built in)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.thrust" valueReference="352" description="Mean tail-rotor thrust (+y): hover torque balance of the paper&apos;s class of helicopter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.f" valueReference="353" description="Tail-rotor frequency (5.7 times the main rotor&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="34.3"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.N" valueReference="354" description="Number of tail-rotor blades (blade passage at N f)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.a1" valueReference="355" description="Vibratory thrust at the blade-passage frequency, relative to the mean" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.a2" valueReference="356" description="Vibratory thrust at twice the blade-passage frequency, relative to the mean" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.phase" valueReference="357" description="Phase of the blade passage at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tailRotor.height" valueReference="358" description="Hub height above the boom axis: the thrust&apos;s arm about it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].y" valueReference="359" description="Lateral (+y) offset of mass 1&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].z" valueReference="360" description="Vertical (+z up) offset of mass 1&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].y" valueReference="361" description="Lateral (+y) offset of mass 2&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].z" valueReference="362" description="Vertical (+z up) offset of mass 2&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].y" valueReference="363" description="Lateral (+y) offset of mass 3&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].z" valueReference="364" description="Vertical (+z up) offset of mass 3&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].y" valueReference="365" description="Lateral (+y) offset of mass 4&apos;s centre of gravity from the boom axis, |y| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].z" valueReference="366" description="Vertical (+z up) offset of mass 4&apos;s centre of gravity from the boom axis, |z| &lt;= L; an offset couples bending and torsion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[1]" valueReference="367" description="Damping ratio of vertical bending mode 1, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[2]" valueReference="368" description="Damping ratio of vertical bending mode 2, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[3]" valueReference="369" description="Damping ratio of vertical bending mode 3, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[4]" valueReference="370" description="Damping ratio of vertical bending mode 4, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[5]" valueReference="371" description="Damping ratio of vertical bending mode 5, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[6]" valueReference="372" description="Damping ratio of vertical bending mode 6, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[7]" valueReference="373" description="Damping ratio of vertical bending mode 7, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[8]" valueReference="374" description="Damping ratio of vertical bending mode 8, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[9]" valueReference="375" description="Damping ratio of vertical bending mode 9, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_vert[10]" valueReference="376" description="Damping ratio of vertical bending mode 10, numbered as the initialisation log lists the modes (among those classified vertical bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[1]" valueReference="377" description="Damping ratio of lateral bending mode 1, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[2]" valueReference="378" description="Damping ratio of lateral bending mode 2, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[3]" valueReference="379" description="Damping ratio of lateral bending mode 3, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[4]" valueReference="380" description="Damping ratio of lateral bending mode 4, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[5]" valueReference="381" description="Damping ratio of lateral bending mode 5, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[6]" valueReference="382" description="Damping ratio of lateral bending mode 6, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[7]" valueReference="383" description="Damping ratio of lateral bending mode 7, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[8]" valueReference="384" description="Damping ratio of lateral bending mode 8, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[9]" valueReference="385" description="Damping ratio of lateral bending mode 9, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_lat[10]" valueReference="386" description="Damping ratio of lateral bending mode 10, numbered as the initialisation log lists the modes (among those classified lateral bending by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[1]" valueReference="387" description="Damping ratio of torsion mode 1, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[2]" valueReference="388" description="Damping ratio of torsion mode 2, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[3]" valueReference="389" description="Damping ratio of torsion mode 3, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[4]" valueReference="390" description="Damping ratio of torsion mode 4, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[5]" valueReference="391" description="Damping ratio of torsion mode 5, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[6]" valueReference="392" description="Damping ratio of torsion mode 6, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[7]" valueReference="393" description="Damping ratio of torsion mode 7, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[8]" valueReference="394" description="Damping ratio of torsion mode 8, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[9]" valueReference="395" description="Damping ratio of torsion mode 9, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_tor[10]" valueReference="396" description="Damping ratio of torsion mode 10, numbered as the initialisation log lists the modes (among those classified torsion by their largest share of kinetic energy), in [0, 1); -1 (default): take zeta" causality="parameter" variability="tunable" initial="exact">
      <Real min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="modes.file" valueReference="397" description="Modal model file (tailboom-modes JSON, docs/modes-file.md): a path, or a name in the FMU&apos;s resources folder; empty: the parametric boom. With a file, the structure parameters (geometry, material, masses, root compliances, mode counts) have no effect" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[1]" valueReference="398" description="Vertical velocity at the centre of strip 1 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[2]" valueReference="399" description="Vertical velocity at the centre of strip 2 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[3]" valueReference="400" description="Vertical velocity at the centre of strip 3 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[4]" valueReference="401" description="Vertical velocity at the centre of strip 4 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[5]" valueReference="402" description="Vertical velocity at the centre of strip 5 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[6]" valueReference="403" description="Vertical velocity at the centre of strip 6 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[7]" valueReference="404" description="Vertical velocity at the centre of strip 7 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[8]" valueReference="405" description="Vertical velocity at the centre of strip 8 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[9]" valueReference="406" description="Vertical velocity at the centre of strip 9 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[10]" valueReference="407" description="Vertical velocity at the centre of strip 10 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[11]" valueReference="408" description="Vertical velocity at the centre of strip 11 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[12]" valueReference="409" description="Vertical velocity at the centre of strip 12 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[13]" valueReference="410" description="Vertical velocity at the centre of strip 13 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[14]" valueReference="411" description="Vertical velocity at the centre of strip 14 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[15]" valueReference="412" description="Vertical velocity at the centre of strip 15 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[16]" valueReference="413" description="Vertical velocity at the centre of strip 16 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[17]" valueReference="414" description="Vertical velocity at the centre of strip 17 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[18]" valueReference="415" description="Vertical velocity at the centre of strip 18 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[19]" valueReference="416" description="Vertical velocity at the centre of strip 19 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot[20]" valueReference="417" description="Vertical velocity at the centre of strip 20 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[1]" valueReference="418" description="Lateral velocity at the centre of strip 1 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[2]" valueReference="419" description="Lateral velocity at the centre of strip 2 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[3]" valueReference="420" description="Lateral velocity at the centre of strip 3 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[4]" valueReference="421" description="Lateral velocity at the centre of strip 4 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[5]" valueReference="422" description="Lateral velocity at the centre of strip 5 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[6]" valueReference="423" description="Lateral velocity at the centre of strip 6 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[7]" valueReference="424" description="Lateral velocity at the centre of strip 7 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[8]" valueReference="425" description="Lateral velocity at the centre of strip 8 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[9]" valueReference="426" description="Lateral velocity at the centre of strip 9 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[10]" valueReference="427" description="Lateral velocity at the centre of strip 10 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[11]" valueReference="428" description="Lateral velocity at the centre of strip 11 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[12]" valueReference="429" description="Lateral velocity at the centre of strip 12 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[13]" valueReference="430" description="Lateral velocity at the centre of strip 13 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[14]" valueReference="431" description="Lateral velocity at the centre of strip 14 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[15]" valueReference="432" description="Lateral velocity at the centre of strip 15 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[16]" valueReference="433" description="Lateral velocity at the centre of strip 16 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[17]" valueReference="434" description="Lateral velocity at the centre of strip 17 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[18]" valueReference="435" description="Lateral velocity at the centre of strip 18 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[19]" valueReference="436" description="Lateral velocity at the centre of strip 19 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_dot[20]" valueReference="437" description="Lateral velocity at the centre of strip 20 of 20, the modal sum of the mode shapes there times the modal rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="loads.file" valueReference="438" description="Periodic load file (CSV of sectional loads by azimuth and station, docs/loads-file.md): a path, or a name in the FMU&apos;s resources folder; empty: none. Its azimuth is the main rotor&apos;s (rotor.f, rotor.phase, rotor.N), whether or not rotor.enabled; each harmonic integrated exactly" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="loads.scale" valueReference="439" description="Every value of loads.file times this (a CFD run moved to another dynamic pressure: q_inf new / q_inf of the run)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loads.harmonics" valueReference="440" description="Harmonics of loads.file kept: the mean and the first K of its period; 0: every one the table resolves" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loads.period" valueReference="441" description="What the rows of loads.file cover: 0 as the file&apos;s header line `# period = ...` says (it must then have one), 1 one revolution of the main rotor (azimuth over 360 deg), 2 one blade passage (over 360/rotor.N deg); a header naming another period is refused" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="48" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="49" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="50" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="51" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="52" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="53" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="54" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="55" dependencies="55"/>
      <Unknown index="56" dependencies="56"/>
      <Unknown index="57" dependencies="57"/>
      <Unknown index="58" dependencies="58"/>
      <Unknown index="59" dependencies="59"/>
      <Unknown index="60" dependencies="60"/>
      <Unknown index="61" dependencies="61"/>
      <Unknown index="62" dependencies="62"/>
      <Unknown index="63" dependencies="63"/>
      <Unknown index="64" dependencies="64"/>
      <Unknown index="65" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="66" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="67" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="68" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="69" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="70" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="71" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="72" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="73" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="74" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="75" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="76" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="77" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="78" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="79" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="80" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="81" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="82" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="83" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="84" dependencies="55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="121" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="122" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="123" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="124" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="125" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="126" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="127" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="128" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="184" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="185" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="186" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="187" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="188" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="189" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="190" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="191" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="192" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="193" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="194" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="195" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="196" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="197" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="198" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="199" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="200" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="201" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="202" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="203" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="204" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="205" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="206" dependencies="250 251 252 253 254 255 256 257 258 259"/>
      <Unknown index="207" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="208" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="209" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="210" dependencies="270 271 272 273 274 275 276 277 278 279"/>
      <Unknown index="211" dependencies="280 281 282 283 284 285 286 287 288 289"/>
      <Unknown index="212" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289"/>
      <Unknown index="213" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289"/>
      <Unknown index="214" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="215" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="216" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="217" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="218" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 56 57 58 59 60 61 62 63 64 119 120 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="399" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="400" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="401" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="402" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="403" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="404" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="405" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="406" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="407" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="408" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="409" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="410" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="411" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="412" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="413" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="414" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="415" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="416" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="417" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="418" dependencies="240 241 242 243 244 245 246 247 248 249"/>
      <Unknown index="419" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="420" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="421" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="422" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="423" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="424" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="425" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="426" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="427" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="428" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="429" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="430" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="431" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="432" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="433" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="434" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="435" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="436" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="437" dependencies="260 261 262 263 264 265 266 267 268 269"/>
      <Unknown index="438" dependencies="260 261 262 263 264 265 266 267 268 269"/>
    </Outputs>
    <Derivatives>
      <Unknown index="290" dependencies="240"/>
      <Unknown index="291" dependencies="241"/>
      <Unknown index="292" dependencies="242"/>
      <Unknown index="293" dependencies="243"/>
      <Unknown index="294" dependencies="244"/>
      <Unknown index="295" dependencies="245"/>
      <Unknown index="296" dependencies="246"/>
      <Unknown index="297" dependencies="247"/>
      <Unknown index="298" dependencies="248"/>
      <Unknown index="299" dependencies="249"/>
      <Unknown index="300" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 55 119 120 240"/>
      <Unknown index="301" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 56 119 120 241"/>
      <Unknown index="302" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 57 119 120 242"/>
      <Unknown index="303" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 58 119 120 243"/>
      <Unknown index="304" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 59 119 120 244"/>
      <Unknown index="305" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 60 119 120 245"/>
      <Unknown index="306" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 61 119 120 246"/>
      <Unknown index="307" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 62 119 120 247"/>
      <Unknown index="308" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 63 119 120 248"/>
      <Unknown index="309" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 64 119 120 249"/>
      <Unknown index="310" dependencies="260"/>
      <Unknown index="311" dependencies="261"/>
      <Unknown index="312" dependencies="262"/>
      <Unknown index="313" dependencies="263"/>
      <Unknown index="314" dependencies="264"/>
      <Unknown index="315" dependencies="265"/>
      <Unknown index="316" dependencies="266"/>
      <Unknown index="317" dependencies="267"/>
      <Unknown index="318" dependencies="268"/>
      <Unknown index="319" dependencies="269"/>
      <Unknown index="320" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 250 260"/>
      <Unknown index="321" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 251 261"/>
      <Unknown index="322" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 252 262"/>
      <Unknown index="323" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 253 263"/>
      <Unknown index="324" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 254 264"/>
      <Unknown index="325" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 255 265"/>
      <Unknown index="326" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 256 266"/>
      <Unknown index="327" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 257 267"/>
      <Unknown index="328" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 258 268"/>
      <Unknown index="329" dependencies="138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 259 269"/>
      <Unknown index="330" dependencies="280"/>
      <Unknown index="331" dependencies="281"/>
      <Unknown index="332" dependencies="282"/>
      <Unknown index="333" dependencies="283"/>
      <Unknown index="334" dependencies="284"/>
      <Unknown index="335" dependencies="285"/>
      <Unknown index="336" dependencies="286"/>
      <Unknown index="337" dependencies="287"/>
      <Unknown index="338" dependencies="288"/>
      <Unknown index="339" dependencies="289"/>
      <Unknown index="340" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 270 280"/>
      <Unknown index="341" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 271 281"/>
      <Unknown index="342" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 272 282"/>
      <Unknown index="343" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 273 283"/>
      <Unknown index="344" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 274 284"/>
      <Unknown index="345" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 275 285"/>
      <Unknown index="346" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 276 286"/>
      <Unknown index="347" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 277 287"/>
      <Unknown index="348" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 278 288"/>
      <Unknown index="349" dependencies="162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 279 289"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="85" dependencies="2 3 11 101 398"/>
      <Unknown index="86" dependencies="2 3 4 5 6 7 8 10 11 12 101 398"/>
      <Unknown index="87" dependencies="2 3 4 5 6 7 11 12 101 398"/>
      <Unknown index="88" dependencies="2 3 4 5 6 7 9 11 12 101 398"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 101 398"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 21 101 398"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 114 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 102 105 108 111 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="219" dependencies="2 3 4 11 101 130 398"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 101 102 103 104 105 106 107 108 109 110 111 112 113 136 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="239" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 103 106 109 112 130 131 132 133 134 135 137 360 361 362 363 364 365 366 367 398"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="243" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="245" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="285" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="286" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="287" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="288" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="289" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="291" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="329" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="331" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="333" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="335" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="337" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="338" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="339" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="340" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="341" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="342" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="343" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="344" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="345" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="346" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="347" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="348" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="349" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 103 106 109 112 130 131 132 133 134 135 137 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="399" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="400" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="401" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="402" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="403" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="405" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="407" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="410" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="411" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="412" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="413" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="414" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="415" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="417" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 351 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="419" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="421" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="423" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="425" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="427" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="429" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="431" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="432" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="433" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="435" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 20 21 25 101 102 103 104 105 106 107 108 109 110 111 112 113 115 116 117 118 136 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 398 439 440 441"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
