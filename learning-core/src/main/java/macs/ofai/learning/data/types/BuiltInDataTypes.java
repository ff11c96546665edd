package macs.ofai.learning.data.types;

import java.util.List;

/** The JDK's basic types (spec 2.2.1) and the project's Index, Action, ColorBlob, Point2dFeature. */
public final class BuiltInDataTypes implements DataTypeProvider {

    @Override
    public List<DataType<?>> dataTypes() {
        return List.of(
                DataType.of(Double.class, s -> Double.valueOf(s.strip())),
                DataType.of(Float.class, s -> Float.valueOf(s.strip())),
                DataType.of(Integer.class, s -> Integer.valueOf(s.strip())),
                DataType.of(Long.class, s -> Long.valueOf(s.strip())),
                DataType.of(Boolean.class, BuiltInDataTypes::parseBoolean),
                DataType.of(String.class, s -> s),
                DataType.of(Index.class, Index::new),
                DataType.of(Action.class, Action::new),
                DataType.of(ColorBlob.class, ColorBlob::new),
                DataType.of(Point2dFeature.class, Point2dFeature::new));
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
