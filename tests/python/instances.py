"""The one way the tests start an fmpy instance of a packed FMU: FMI 2.0 or
3.0, Co-Simulation or Model Exchange, with parameters set in initialization
mode, each by its declared type."""
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave

CLASSES = {(2, "cs"): FMU2Slave, (3, "cs"): FMU3Slave, (2, "me"): FMU2Model, (3, "me"): FMU3Model}


def start(path, name, params=None, *, model="TailBoom", interface="cs", log=None):
    """An instance of `model` in the FMU at `path`, initialized at t = 0.

    Returns (instance, name -> value reference, model description, status of
    ExitInitializationMode). A Model Exchange instance is left in
    continuous-time mode. `log` is fmpy's callbacks object, turning logging on.
    """
    path = str(path)
    md = read_model_description(path)
    version = 3 if md.fmiVersion.startswith("3") else 2
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inst = CLASSES[version, interface](
        guid=md.guid, unzipDirectory=extract(path), modelIdentifier=model, instanceName=name)
    if version == 3:
        inst.instantiate(loggingOn=log is not None)
        inst.enterInitializationMode(startTime=0.0)
    else:
        inst.instantiate(loggingOn=log is not None, callbacks=log)
        inst.setupExperiment(startTime=0.0)
        inst.enterInitializationMode()
    types = {v.name: v.type for v in md.modelVariables}
    setters = {"Boolean": inst.setBoolean, "Real": inst.setReal if version == 2 else None,
               "Float64": inst.setFloat64 if version == 3 else None,
               "Integer": inst.setInteger if version == 2 else None, "Int32": inst.setInt32 if version == 3 else None}
    for key, value in (params or {}).items():
        setters[types[key]]([vr[key]], [value])
    status = inst.exitInitializationMode()
    if interface == "me":
        if version == 3:
            inst.updateDiscreteStates()
        else:
            inst.newDiscreteStates()
        inst.enterContinuousTimeMode()
    return inst, vr, md, status


def recorder():
    """FMI 2.0 callbacks for `start(..., log=)` that keep every message the
    FMU logs: returns (callbacks, lines), lines a list of (status, category,
    message) that fills as the FMU logs."""
    from ctypes import byref
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    lines = []

    def logger(env, instance, status, category, message):
        lines.append((status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(callbacks))  # formats the "%s" message natively (ctypes cannot read varargs)
    callbacks._keep = logger  # the Python function must outlive the instance
    return callbacks, lines


class Slave:
    """An fmpy FMI 2.0 Co-Simulation instance of TailBoom left in
    initialization mode, logging every message into `lines` (see recorder)."""

    def __init__(self, fmu, name):
        md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.callbacks, self.lines = recorder()
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="TailBoom",
                             instanceName=name)
        self.fmu.instantiate(loggingOn=True, callbacks=self.callbacks)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def messages(self, status):
        """The messages logged with `status` (3: fmi2Error), in order."""
        return [m for s, _, m in self.lines if s == status]
