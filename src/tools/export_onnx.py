#!/usr/bin/python3
"""Builds the ONNX model of a policy described by export_policy.

  export_onnx.py DESCRIPTION.json OUTPUT.onnx

DESCRIPTION.json (ppo_tracking/export/onnx_description.hpp) lists the
argument's entries and the actor's layers; the parameters are raw float32
beside it. The graph, with the onnx package's helper API (opset 13):

  state    double [batch, 2]      (w_in, w_out), rad/s
  horizon  double [batch, N + 1]  r_k .. r_k+N
  T_cap    float  [batch, 1]      max(0, u), u the actor's mean

The argument's entries are computed in double (Sub of Slices and centring
constants, as ArgumentLayout::build does), concatenated and Cast to float;
then Gemm and the activation per layer, and Relu for max(0, u). The model
passes onnx.checker (full check, with shape inference) before it is written,
atomically (temporary file, then rename).
"""
import json
import os
import sys

import numpy
import onnx
from onnx import TensorProto, helper, numpy_helper

OPSET = 13


class GraphBuilder:
    def __init__(self):
        self.nodes = []
        self.initializers = []
        self.count = 0

    def fresh(self, stem):
        self.count += 1
        return f"{stem}_{self.count}"

    def constant(self, stem, array):
        name = self.fresh(stem)
        self.initializers.append(numpy_helper.from_array(array, name))
        return name

    def node(self, op, inputs, stem, **attributes):
        output = self.fresh(stem)
        self.nodes.append(helper.make_node(op, inputs, [output], name=output, **attributes))
        return output

    def column(self, tensor, index, stem):
        """tensor[:, index:index + 1]"""
        starts = self.constant("start", numpy.array([index], dtype=numpy.int64))
        ends = self.constant("end", numpy.array([index + 1], dtype=numpy.int64))
        axes = self.constant("axis", numpy.array([1], dtype=numpy.int64))
        return self.node("Slice", [tensor, starts, ends, axes], stem)


def term(builder, spec):
    source = spec["source"]
    if source == "input_speed":
        return builder.column("state", 0, "w_in")
    if source == "output_speed":
        return builder.column("state", 1, "w_out")
    if source == "reference":
        return builder.column("horizon", spec["index"], f"r_{spec['index']}")
    if source == "constant":
        return builder.constant("centring", numpy.array([spec["value"]], dtype=numpy.float64))
    raise ValueError(f"unknown argument term source '{source}'")


def activation(builder, name, tensor):
    if name == "tanh":
        return builder.node("Tanh", [tensor], "tanh")
    if name == "relu":
        return builder.node("Relu", [tensor], "relu")
    if name == "-relu":
        return builder.node("Neg", [builder.node("Relu", [tensor], "relu")], "negative_relu")
    if name == "linear":
        return tensor
    raise ValueError(f"unknown activation '{name}'")


def build_model(description, parameters):
    builder = GraphBuilder()
    entries = [
        builder.node("Sub", [term(builder, e["minuend"]), term(builder, e["subtrahend"])], "entry")
        for e in description["entries"]
    ]
    argument_double = builder.node("Concat", entries, "argument_double", axis=1)
    tensor = builder.node("Cast", [argument_double], "argument", to=TensorProto.FLOAT)
    for index, layer in enumerate(description["layers"]):
        inputs, outputs = layer["inputs"], layer["outputs"]
        offset = layer["weight_offset"]
        # Column-major outputs x inputs: row i of the reshape is column i of W.
        weight = parameters[offset:offset + inputs * outputs].reshape(inputs, outputs).T
        bias = parameters[layer["bias_offset"]:layer["bias_offset"] + outputs]
        w = builder.constant(f"layer{index}_weight", numpy.ascontiguousarray(weight))
        b = builder.constant(f"layer{index}_bias", numpy.ascontiguousarray(bias))
        z = builder.node("Gemm", [tensor, w, b], f"layer{index}", transB=1)
        tensor = activation(builder, layer["activation"], z)
    builder.nodes.append(helper.make_node("Relu", [tensor], ["T_cap"], name="T_cap"))

    horizon = description["horizon"]
    graph = helper.make_graph(
        builder.nodes,
        f"ppo_tracking_{description['argument']}",
        [helper.make_tensor_value_info("state", TensorProto.DOUBLE, ["batch", 2]),
         helper.make_tensor_value_info("horizon", TensorProto.DOUBLE, ["batch", horizon + 1])],
        [helper.make_tensor_value_info("T_cap", TensorProto.FLOAT, ["batch", 1])],
        builder.initializers,
        doc_string="state = (w_in, w_out) in rad/s, horizon = r_k .. r_k+N, "
                   "T_cap = max(0, mean action) in Nm")
    model = helper.make_model(graph, producer_name="ppo_tracking export_policy",
                              opset_imports=[helper.make_opsetid("", OPSET)],
                              doc_string=f"{description['argument']} policy of {description['origin']}")
    helper.set_model_props(model, {"argument": description["argument"],
                                   "horizon": str(horizon), "origin": description["origin"]})
    return model


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    description_path, output = argv[1], argv[2]
    with open(description_path, encoding="utf-8") as f:
        description = json.load(f)
    parameters = numpy.fromfile(
        os.path.join(os.path.dirname(description_path), description["parameters"]), dtype="<f4")
    model = build_model(description, parameters)
    onnx.checker.check_model(model, full_check=True)
    temporary = f"{output}.tmp.{os.getpid()}"
    try:
        onnx.save(model, temporary)
        os.replace(temporary, output)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
