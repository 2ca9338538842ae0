<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TailBoom" guid="{c6497c15-3021-bfd3-131b-c1f14815db98}" description="Helicopter tail-boom vibrations: modal Euler-Bernoulli cantilever (Batrakov et al. 2017), exact modal integration" version="0.1.0" generationTool="tailboom 0.1.0 (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TailBoom" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="f[1]" valueReference="90" description="Natural frequency of bending mode 1 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="91" description="Natural frequency of bending mode 2 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="92" description="Natural frequency of bending mode 3 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="93" description="Natural frequency of bending mode 4 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="94" description="Natural frequency of bending mode 5 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="95" description="Natural frequency of bending mode 6 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[7]" valueReference="96" description="Natural frequency of bending mode 7 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[8]" valueReference="97" description="Natural frequency of bending mode 8 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[9]" valueReference="98" description="Natural frequency of bending mode 9 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[10]" valueReference="99" description="Natural frequency of bending mode 10 (closed form, or numerical for a tapered, loaded or flexibly held boom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="taper" valueReference="100" description="false: the equivalent uniform boom; true: tapered, D(x) = (1 + gamma)(D1 + (D2 - D1) x/L), the section formulas evaluated at each x" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].m" valueReference="101" description="Concentrated mass 1 on the boom axis (tail rotor, gearbox, fin...); 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].x" valueReference="102" description="Station of mass 1 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[1].J" valueReference="103" description="Rotary inertia of mass 1 about the bending axis (it resists the slope w&apos;)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].m" valueReference="104" description="Concentrated mass 2 on the boom axis (tail rotor, gearbox, fin...); 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].x" valueReference="105" description="Station of mass 2 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[2].J" valueReference="106" description="Rotary inertia of mass 2 about the bending axis (it resists the slope w&apos;)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].m" valueReference="107" description="Concentrated mass 3 on the boom axis (tail rotor, gearbox, fin...); 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].x" valueReference="108" description="Station of mass 3 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[3].J" valueReference="109" description="Rotary inertia of mass 3 about the bending axis (it resists the slope w&apos;)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].m" valueReference="110" description="Concentrated mass 4 on the boom axis (tail rotor, gearbox, fin...); 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].x" valueReference="111" description="Station of mass 4 from the root, 0 &lt; x &lt;= L (checked when the mass is present)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mass[4].J" valueReference="112" description="Rotary inertia of mass 4 about the bending axis (it resists the slope w&apos;)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="root.compliance" valueReference="113" description="Rotational flexibility of the root attachment, w&apos;(0) = c M(0); 0 = clamped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m)" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].x" valueReference="114" description="Station of strain gauge 1, 0 &lt;= x &lt; L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].x" valueReference="115" description="Station of strain gauge 2, 0 &lt;= x &lt; L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].x" valueReference="116" description="Station of strain gauge 3, 0 &lt;= x &lt; L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].x" valueReference="117" description="Station of strain gauge 4, 0 &lt;= x &lt; L" causality="parameter" variability="fixed" initial="exact">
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
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="51" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="52" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="53" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="121" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="122" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="123" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="124" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="125" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="126" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="127" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
      <Unknown index="128" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 119 120"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies="2 3 11 101"/>
      <Unknown index="86" dependencies="2 3 4 5 6 7 8 10 11 12 101"/>
      <Unknown index="87" dependencies="2 3 4 5 6 7 11 12 101"/>
      <Unknown index="88" dependencies="2 3 4 5 6 7 9 11 12 101"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 101"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 20 21 101"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 10 11 12 101 102 103 104 105 106 107 108 109 110 111 112 113 114"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
