"""An evaluator of the ONNX operators export_policy uses, in numpy.

Independent of the exporter: it reads the graph's nodes and initializers
from the file and runs them in order (an ONNX graph is topologically
sorted), by the operator definitions of opset 13. Float tensors stay float32
as ONNX prescribes (Gemm through numpy's matmul: BLAS sgemm, its own
summation order); Tanh is evaluated in double and rounded to float32, within
an ulp of tanh. Unknown operators or attributes are errors, so the exporter
cannot use an operator this evaluator does not check.
"""
import numpy
import onnx
from onnx import helper, numpy_helper


def _attributes(node):
    return {a.name: helper.get_attribute_value(a) for a in node.attribute}


def _slice(data, starts, ends, axes, steps=None):
    index = [slice(None)] * data.ndim
    steps = numpy.ones_like(starts) if steps is None else steps
    for start, end, axis, step in zip(starts, ends, axes, steps):
        index[int(axis)] = slice(int(start), int(end), int(step))
    return data[tuple(index)]


def _gemm(a, b, c, alpha=1.0, beta=1.0, transA=0, transB=0):
    a = a.T if transA else a
    b = b.T if transB else b
    product = a @ b
    if alpha != 1.0:
        product = numpy.float32(alpha) * product
    return product + (c if beta == 1.0 else numpy.float32(beta) * c)


_CAST = {onnx.TensorProto.FLOAT: numpy.float32, onnx.TensorProto.DOUBLE: numpy.float64}

_OPERATORS = {
    "Slice": lambda inputs, attributes: _slice(*inputs),
    "Sub": lambda inputs, attributes: inputs[0] - inputs[1],
    "Concat": lambda inputs, attributes: numpy.concatenate(inputs, axis=attributes["axis"]),
    "Cast": lambda inputs, attributes: inputs[0].astype(_CAST[attributes["to"]]),
    "Gemm": lambda inputs, attributes: _gemm(*inputs, **attributes),
    "Tanh": lambda inputs, attributes: numpy.tanh(inputs[0].astype(numpy.float64)).astype(
        inputs[0].dtype),
    "Relu": lambda inputs, attributes: numpy.maximum(inputs[0], inputs[0].dtype.type(0)),
    "Neg": lambda inputs, attributes: -inputs[0],
}
_ALLOWED_ATTRIBUTES = {"Concat": {"axis"}, "Cast": {"to"},
                       "Gemm": {"alpha", "beta", "transA", "transB"}}


def evaluate(model, feeds):
    """Runs `model` (ModelProto) on `feeds` (name -> array); returns name -> array."""
    values = {i.name: numpy_helper.to_array(i) for i in model.graph.initializer}
    values.update(feeds)
    for node in model.graph.node:
        if node.op_type not in _OPERATORS:
            raise ValueError(f"operator {node.op_type} ({node.name}) is not supported")
        attributes = _attributes(node)
        unknown = set(attributes) - _ALLOWED_ATTRIBUTES.get(node.op_type, set())
        if unknown:
            raise ValueError(f"{node.name}: unsupported attributes {sorted(unknown)}")
        result = _OPERATORS[node.op_type]([values[name] for name in node.input], attributes)
        values[node.output[0]] = result
    return {o.name: values[o.name] for o in model.graph.output}
