package macs.ofai.learning.data.types;

import java.util.List;

import macs.ofai.learning.data.PlainNumbers;

/**
 * The JDK's basic types (spec 2.2.1) and the project's Index, Action, ColorBlob, Point2dFeature.
 * Numbers are read as plain decimal numbers ({@link PlainNumbers}): no NaN, Infinity, hex, Java
 * suffixes or other scripts' digits.
 */
public final class BuiltInDataTypes implements DataTypeProvider {

    @Override
    public List<DataType<?>> dataTypes() {
        return List.of(
                DataType.of(Double.class, s -> PlainNumbers.parseDouble(s, "java.lang.Double")),
                DataType.of(Float.class, BuiltInDataTypes::parseFloat),
                DataType.of(Integer.class, PlainNumbers::parseInt),
                DataType.of(Long.class, PlainNumbers::parseLong),
                DataType.of(Boolean.class, BuiltInDataTypes::parseBoolean),
                DataType.of(String.class, s -> s),
                DataType.of(Index.class, Index::new),
                DataType.of(Action.class, Action::new),
                DataType.of(ColorBlob.class, ColorBlob::new),
                DataType.of(Point2dFeature.class, Point2dFeature::new));
    }

    /** A plain decimal within the range of a float (a double literal that only overflows a float is refused too). */
    private static Float parseFloat(String s) {
        float f = (float) PlainNumbers.parseDouble(s, "java.lang.Float");
        if (Float.isInfinite(f)) {
            throw new NumberFormatException("java.lang.Float: '" + s.strip() + "' is too large for a float");
        }
        return f;
    }

    private static Boolean parseBoolean(String s) {
        String v = s.strip();
        if (v.equals("true")) {
            return Boolean.TRUE;
        }
        if (v.equals("false")) {
            return Boolean.FALSE;
        }
        throw new IllegalArgumentException("not a java.lang.Boolean: '" + s + "'");
    }
}
