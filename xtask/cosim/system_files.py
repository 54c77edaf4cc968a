"""System files of the closed loop: an SSP 1.0 archive and an OSP system structure.

- `write_ssp(fmus, case, path)`: `ClosedLoop.ssp`, a ZIP with `SystemStructure.ssd` (SSP 1.0,
  namespaces http://ssp-standard.org/SSP1/...) and the three FMUs under `resources/`. Each
  component lists the connectors of its FMU's inputs and outputs; the parameters of
  `loop_definition.parameters(case)` are inline ParameterBindings, no String among them for a
  built-in aircraft (`aircraft_type`, Integer). SSP 1.0 applies every ParameterBinding of a
  component (the ParameterSet's name only names it); ecos applies only the sets of the one
  name given at its initialization, so every component's set has the same name
  (`PARAMETER_SET`). The fixed communication step is written twice, as vendor annotations
  (allowed by SSP): OSP's of the DefaultExperiment (libcosim) and OpenModelica's of the system
  (OMSimulator loads an SSD only with it: a weakly coupled system, its fixed-step master).
- `write_osp(fmus, case, directory)`: `OspSystemStructure.xml` (the OSP MSMI format of
  libcosim), with the FMUs referenced by absolute file paths, initial values and connections.

Both are written with the standard library only (zipfile, xml.etree). The element prefixes
ssd:, ssc:, ssv: and osp: are the conventional ones; libcosim's SSP parser matches them
literally, so they are not left to the XML library's choice.
"""

import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

from fmpy import read_model_description

import loop_definition as loop

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}
OSP_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
for _prefix, _uri in NS.items():
    ET.register_namespace(_prefix, _uri)

SSD_NAME = "SystemStructure.ssd"
SSP_NAME = "ClosedLoop.ssp"
OSP_NAME = "OspSystemStructure.xml"
# The one name of every component's ParameterSet: ecos applies the sets of one name per run
# (ecospy: `EcosSimulation.init(parameter_set=PARAMETER_SET)`).
PARAMETER_SET = "ClosedLoop"


def q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


def interface(fmu_path):
    """[(name, causality, type)] of the FMU's inputs and outputs, in modelDescription order."""
    md = read_model_description(str(fmu_path))
    return [(v.name, v.causality, v.type) for v in md.modelVariables
            if v.causality in ("input", "output")]


def check_wiring(fmus, case):
    """Every connection joins an existing output to an existing input of the same type, and
    every parameter exists; raises ValueError naming the first missing variable."""
    variables = {}
    for component, path in fmus.items():
        md = read_model_description(str(path))
        variables[component] = {v.name: v for v in md.modelVariables}
    for src, out, dst, inp in loop.connections(case.autopilot):
        for component, name, causality in [(src, out, "output"), (dst, inp, "input")]:
            v = variables[component].get(name)
            if v is None or v.causality != causality:
                raise ValueError(f"{component} ({fmus[component]}) has no {causality} `{name}`")
    for component, values in loop.parameters(case).items():
        for name in values:
            v = variables[component].get(name)
            if v is None or v.causality not in ("parameter", "input"):
                raise ValueError(f"{component} ({fmus[component]}) has no parameter `{name}`")
    return variables


def _value_element(parent, prefix, value):
    if isinstance(value, bool):
        ET.SubElement(parent, q(prefix, "Boolean") if prefix else "Boolean",
                      value="true" if value else "false")
    elif isinstance(value, int):
        ET.SubElement(parent, q(prefix, "Integer") if prefix else "Integer", value=str(value))
    elif isinstance(value, float):
        ET.SubElement(parent, q(prefix, "Real") if prefix else "Real", value=repr(value))
    else:
        ET.SubElement(parent, q(prefix, "String") if prefix else "String", value=str(value))


def ssd_tree(fmus, case):
    """The SystemStructureDescription element of the loop; `fmus` maps component -> FMU path."""
    check_wiring(fmus, case)
    root = ET.Element(q("ssd", "SystemStructureDescription"), version="1.0", name="ClosedLoop",
                      description="Rotorcraft, autopilot and Dryden turbulence, closed loop")
    system = ET.SubElement(root, q("ssd", "System"), name="ClosedLoop",
                           description=case.label())
    elements = ET.SubElement(system, q("ssd", "Elements"))
    values = loop.parameters(case)
    for component in loop.INIT_ORDER:
        path = Path(fmus[component])
        el = ET.SubElement(elements, q("ssd", "Component"), name=component,
                           type="application/x-fmu-sharedlibrary",
                           source=f"resources/{path.name}")
        connectors = ET.SubElement(el, q("ssd", "Connectors"))
        for name, causality, vtype in interface(path):
            c = ET.SubElement(connectors, q("ssd", "Connector"), name=name, kind=causality)
            ET.SubElement(c, q("ssc", vtype))
        bindings = ET.SubElement(el, q("ssd", "ParameterBindings"))
        binding = ET.SubElement(bindings, q("ssd", "ParameterBinding"))
        pvalues = ET.SubElement(binding, q("ssd", "ParameterValues"))
        pset = ET.SubElement(pvalues, q("ssv", "ParameterSet"), version="1.0",
                             name=PARAMETER_SET)
        params = ET.SubElement(pset, q("ssv", "Parameters"))
        for name, value in values[component].items():
            p = ET.SubElement(params, q("ssv", "Parameter"), name=name)
            _value_element(p, "ssv", value)
    wiring = loop.connections(case.autopilot)
    wires = ET.SubElement(system, q("ssd", "Connections")) if wiring else None
    for src, out, dst, inp in wiring:
        ET.SubElement(wires, q("ssd", "Connection"), startElement=src, startConnector=out,
                      endElement=dst, endConnector=inp)
    system_annotations = ET.SubElement(system, q("ssd", "Annotations"))
    oms = ET.SubElement(system_annotations, q("ssc", "Annotation"), type="org.openmodelica")
    info = ET.SubElement(ET.SubElement(oms, q("oms", "Annotations")),
                         q("oms", "SimulationInformation"))
    ET.SubElement(info, q("oms", "FixedStepMaster"), description="oms-ma",
                  stepSize=repr(case.step), absoluteTolerance="0.0001",
                  relativeTolerance="0.0001")
    experiment = ET.SubElement(root, q("ssd", "DefaultExperiment"), startTime="0.0",
                               stopTime=repr(float(case.duration)))
    annotations = ET.SubElement(experiment, q("ssd", "Annotations"))
    annotation = ET.SubElement(annotations, q("ssc", "Annotation"),
                               type="com.opensimulationplatform")
    algorithm = ET.SubElement(annotation, q("osp", "Algorithm"))
    ET.SubElement(algorithm, q("osp", "FixedStepAlgorithm"), baseStepSize=repr(case.step))
    ET.indent(root)
    return root


def write_ssp(fmus, case, path):
    """Write the SSP archive `path` (SystemStructure.ssd + resources/*.fmu); returns it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ssd = ET.tostring(ssd_tree(fmus, case), encoding="UTF-8", xml_declaration=True)
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr(SSD_NAME, ssd)
        for component in loop.INIT_ORDER:
            fmu = Path(fmus[component])
            z.write(fmu, f"resources/{fmu.name}")
    return path


def osp_tree(fmus, case):
    """The OspSystemStructure element: the same loop in libcosim's own format."""
    check_wiring(fmus, case)

    def t(tag):
        return f"{{{OSP_NS}}}{tag}"

    ET.register_namespace("", OSP_NS)
    root = ET.Element(t("OspSystemStructure"), version="0.1")
    ET.SubElement(root, t("StartTime")).text = "0.0"
    ET.SubElement(root, t("BaseStepSize")).text = repr(case.step)
    ET.SubElement(root, t("Algorithm")).text = "fixedStep"
    simulators = ET.SubElement(root, t("Simulators"))
    values = loop.parameters(case)
    for component in loop.INIT_ORDER:
        sim = ET.SubElement(simulators, t("Simulator"), name=component,
                            source=Path(fmus[component]).resolve().as_uri())
        initial = ET.SubElement(sim, t("InitialValues"))
        for name, value in values[component].items():
            iv = ET.SubElement(initial, t("InitialValue"), variable=name)
            if isinstance(value, bool):
                ET.SubElement(iv, t("Boolean"), value="true" if value else "false")
            elif isinstance(value, int):
                ET.SubElement(iv, t("Integer"), value=str(value))
            elif isinstance(value, float):
                ET.SubElement(iv, t("Real"), value=repr(value))
            else:
                ET.SubElement(iv, t("String"), value=str(value))
    wires = ET.SubElement(root, t("Connections"))
    for src, out, dst, inp in loop.connections(case.autopilot):
        c = ET.SubElement(wires, t("VariableConnection"))
        ET.SubElement(c, t("Variable"), simulator=src, name=out)
        ET.SubElement(c, t("Variable"), simulator=dst, name=inp)
    ET.indent(root)
    return root


def write_osp(fmus, case, directory):
    """Write `directory`/OspSystemStructure.xml; returns its path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / OSP_NAME
    ET.ElementTree(osp_tree(fmus, case)).write(path, encoding="UTF-8", xml_declaration=True)
    return path
