package macs.ofai.learning.esgm;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;

import macs.ofai.esgm.AttributeValuePair;
import macs.ofai.esgm.BasicValue;
import macs.ofai.esgm.EntityFrame;
import macs.ofai.esgm.ValueKind;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.data.types.Point2dFeature;

/**
 * Turns the ESGM's EntityFrames (named sets of attribute-value pairs) back into the learning
 * architecture's data types, and values into frames (spec 4.1.2).
 *
 * <p>The frame's name says what it is; its attributes must be exactly those of the table below,
 * each of its value kind (esgm-bridge/DATA-STRUCTURES.md is the same table with the semantics):
 *
 * <table>
 * <caption>EntityFrame name, attributes and the resulting type</caption>
 * <tr><th>name</th><th>attributes (value kind)</th><th>type</th></tr>
 * <tr><td>Double</td><td>value (double)</td><td>{@link Double}</td></tr>
 * <tr><td>Integer</td><td>value (long)</td><td>{@link Integer}</td></tr>
 * <tr><td>Long</td><td>value (long long)</td><td>{@link Long}</td></tr>
 * <tr><td>Boolean</td><td>value (boolean)</td><td>{@link Boolean}</td></tr>
 * <tr><td>String</td><td>value (string)</td><td>{@link String}</td></tr>
 * <tr><td>Index</td><td>index (long)</td><td>{@link Index}</td></tr>
 * <tr><td>Action</td><td>action (string)</td><td>{@link Action}</td></tr>
 * <tr><td>ColorBlob</td><td>x, y, size (double); red, green, blue (long)</td><td>{@link ColorBlob}</td></tr>
 * <tr><td>Point2dFeature</td><td>x, y, scale, orientation (double)</td><td>{@link Point2dFeature}</td></tr>
 * <tr><td>BehaviourState</td><td>behaviour (string), active (boolean)</td><td>{@link BehaviourState}
 *     (stored as {@link Action}, see {@link #storedType})</td></tr>
 * </table>
 *
 * <p>Strict on purpose: a missing, repeated or unknown attribute, or a value of another kind (a
 * long where a double is expected), is a {@link FrameConversionException} naming the frame and the
 * attribute, never a silent default. Immutable and thread-safe.
 */
public final class DataStructureConverter {

    private record Field(String attribute, ValueKind kind) {
    }

    private record Entity(String name, Class<?> type, Field[] fields, Function<Object[], Object> build,
            Function<Object, Object[]> split) {
    }

    private static final Map<String, Entity> BY_NAME = new LinkedHashMap<>();
    private static final Map<Class<?>, Entity> BY_TYPE = new LinkedHashMap<>();

    static {
        define("Double", Double.class, a -> a[0], v -> new Object[] {v}, f("value", ValueKind.VK_DOUBLE));
        define("Integer", Integer.class, a -> a[0], v -> new Object[] {v}, f("value", ValueKind.VK_LONG));
        define("Long", Long.class, a -> a[0], v -> new Object[] {v}, f("value", ValueKind.VK_LONGLONG));
        define("Boolean", Boolean.class, a -> a[0], v -> new Object[] {v}, f("value", ValueKind.VK_BOOLEAN));
        define("String", String.class, a -> a[0], v -> new Object[] {v}, f("value", ValueKind.VK_STRING));
        define("Index", Index.class, a -> new Index((Integer) a[0]), v -> new Object[] {((Index) v).value()},
                f("index", ValueKind.VK_LONG));
        define("Action", Action.class, a -> new Action((String) a[0]), v -> new Object[] {((Action) v).name()},
                f("action", ValueKind.VK_STRING));
        define("ColorBlob", ColorBlob.class,
                a -> new ColorBlob((Double) a[0], (Double) a[1], (Double) a[2], (Integer) a[3], (Integer) a[4],
                        (Integer) a[5]),
                v -> {
                    ColorBlob b = (ColorBlob) v;
                    return new Object[] {b.x(), b.y(), b.size(), b.red(), b.green(), b.blue()};
                },
                f("x", ValueKind.VK_DOUBLE), f("y", ValueKind.VK_DOUBLE), f("size", ValueKind.VK_DOUBLE),
                f("red", ValueKind.VK_LONG), f("green", ValueKind.VK_LONG), f("blue", ValueKind.VK_LONG));
        define("Point2dFeature", Point2dFeature.class,
                a -> new Point2dFeature((Double) a[0], (Double) a[1], (Double) a[2], (Double) a[3]),
                v -> {
                    Point2dFeature p = (Point2dFeature) v;
                    return new Object[] {p.x(), p.y(), p.scale(), p.orientation()};
                },
                f("x", ValueKind.VK_DOUBLE), f("y", ValueKind.VK_DOUBLE), f("scale", ValueKind.VK_DOUBLE),
                f("orientation", ValueKind.VK_DOUBLE));
        define("BehaviourState", BehaviourState.class,
                a -> new BehaviourState((String) a[0], (Boolean) a[1]),
                v -> {
                    BehaviourState s = (BehaviourState) v;
                    return new Object[] {s.behaviour(), s.active()};
                },
                f("behaviour", ValueKind.VK_STRING), f("active", ValueKind.VK_BOOLEAN));
    }

    private static Field f(String attribute, ValueKind kind) {
        return new Field(attribute, kind);
    }

    private static void define(String name, Class<?> type, Function<Object[], Object> build,
            Function<Object, Object[]> split, Field... fields) {
        Entity e = new Entity(name, type, fields, build, split);
        BY_NAME.put(name, e);
        BY_TYPE.put(type, e);
    }

    /** The EntityFrame names this converter knows, in the table's order. */
    public Set<String> entityNames() {
        return Collections.unmodifiableSet(BY_NAME.keySet());
    }

    /**
     * The type a frame of this name converts to.
     *
     * @throws FrameConversionException if the name is not in the table
     */
    public Class<?> typeOf(String entityName) throws FrameConversionException {
        return entity(entityName).type();
    }

    /**
     * The type a trajectory of frames of this name holds: {@link #typeOf}, except that
     * BehaviourState is stored as {@link Action}.
     *
     * @throws FrameConversionException if the name is not in the table
     */
    public Class<?> storedType(String entityName) throws FrameConversionException {
        Class<?> t = typeOf(entityName);
        return t == BehaviourState.class ? Action.class : t;
    }

    /** The value to store for a converted value: {@link BehaviourState#toAction()} for a state. */
    public static Object toStored(Object value) {
        return value instanceof BehaviourState s ? s.toAction() : value;
    }

    private static Entity entity(String name) throws FrameConversionException {
        Entity e = BY_NAME.get(name);
        if (e == null) {
            throw new FrameConversionException("frame '" + name + "': unknown entity name (known: "
                    + String.join(", ", BY_NAME.keySet()) + ")");
        }
        return e;
    }

    /**
     * The value a frame stands for.
     *
     * @throws FrameConversionException if the name is unknown, an attribute is missing, repeated,
     *                                  unknown or of the wrong kind, or the values are out of range
     */
    public Object toValue(EntityFrame frame) throws FrameConversionException {
        if (frame == null || frame.name == null) {
            throw new FrameConversionException("frame without a name");
        }
        Entity e = entity(frame.name);
        Field[] fields = e.fields();
        Object[] values = new Object[fields.length];
        AttributeValuePair[] pairs = frame.attributes == null ? new AttributeValuePair[0] : frame.attributes;
        for (AttributeValuePair p : pairs) {
            int k = indexOf(fields, p.attribute);
            if (k < 0) {
                throw new FrameConversionException("frame '" + e.name() + "': unknown attribute '" + p.attribute
                        + "' (expected " + describe(fields) + ")");
            }
            if (values[k] != null) {
                throw new FrameConversionException("frame '" + e.name() + "': attribute '" + p.attribute
                        + "' given twice");
            }
            values[k] = read(e, fields[k], p.value);
        }
        for (int k = 0; k < fields.length; k++) {
            if (values[k] == null) {
                throw new FrameConversionException("frame '" + e.name() + "': attribute '" + fields[k].attribute()
                        + "' (" + kindName(fields[k].kind()) + ") missing");
            }
        }
        try {
            return e.build().apply(values);
        } catch (IllegalArgumentException ex) {
            throw new FrameConversionException("frame '" + e.name() + "': " + ex.getMessage());
        }
    }

    private static int indexOf(Field[] fields, String attribute) {
        for (int i = 0; i < fields.length; i++) {
            if (fields[i].attribute().equals(attribute)) {
                return i;
            }
        }
        return -1;
    }

    private static Object read(Entity e, Field field, BasicValue v) throws FrameConversionException {
        if (v == null) {
            throw new FrameConversionException("frame '" + e.name() + "': attribute '" + field.attribute()
                    + "' has no value");
        }
        ValueKind kind = v.discriminator();
        if (kind.value() != field.kind().value()) {
            throw new FrameConversionException("frame '" + e.name() + "': attribute '" + field.attribute()
                    + "' is a " + kindName(kind) + ", expected a " + kindName(field.kind()));
        }
        return switch (kind.value()) {
            case ValueKind._VK_BOOLEAN -> v.bool_value();
            case ValueKind._VK_LONG -> v.long_value();
            case ValueKind._VK_LONGLONG -> v.longlong_value();
            case ValueKind._VK_DOUBLE -> checkDouble(e, field, v.double_value());
            case ValueKind._VK_STRING -> v.string_value();
            default -> throw new FrameConversionException("frame '" + e.name() + "': attribute '"
                    + field.attribute() + "' has an unknown value kind " + kind.value());
        };
    }

    private static Double checkDouble(Entity e, Field field, double d) throws FrameConversionException {
        if (!Double.isFinite(d)) {
            // a trajectory holds finite numbers only (they are stored as plain decimals)
            throw new FrameConversionException("frame '" + e.name() + "': attribute '" + field.attribute()
                    + "' is " + d + ", not a finite number");
        }
        return d;
    }

    private static String describe(Field[] fields) {
        List<String> s = new ArrayList<>();
        for (Field f : fields) {
            s.add(f.attribute() + " (" + kindName(f.kind()) + ")");
        }
        return String.join(", ", s);
    }

    /** The IDL name of a value kind, for messages. */
    static String kindName(ValueKind k) {
        return switch (k.value()) {
            case ValueKind._VK_BOOLEAN -> "boolean";
            case ValueKind._VK_LONG -> "long";
            case ValueKind._VK_LONGLONG -> "long long";
            case ValueKind._VK_DOUBLE -> "double";
            case ValueKind._VK_STRING -> "string";
            default -> "kind " + k.value();
        };
    }

    /**
     * The frame that stands for {@code value} (the way back, as the ESGM side builds it).
     *
     * @throws IllegalArgumentException if the value's type is not in the table
     */
    public EntityFrame toFrame(Object value) {
        Entity e = value == null ? null : BY_TYPE.get(value.getClass());
        if (e == null) {
            throw new IllegalArgumentException("no EntityFrame for "
                    + (value == null ? "null" : value.getClass().getName()) + " (known types: "
                    + String.join(", ", BY_NAME.keySet()) + ")");
        }
        Object[] parts = e.split().apply(value);
        AttributeValuePair[] pairs = new AttributeValuePair[parts.length];
        for (int i = 0; i < parts.length; i++) {
            pairs[i] = new AttributeValuePair(e.fields()[i].attribute(), basic(e.fields()[i].kind(), parts[i]));
        }
        return new EntityFrame(e.name(), pairs);
    }

    /** A BasicValue of that kind holding {@code v} (Boolean, Integer, Long, Double or String). */
    public static BasicValue basic(ValueKind kind, Object v) {
        BasicValue b = new BasicValue();
        switch (kind.value()) {
            case ValueKind._VK_BOOLEAN -> b.bool_value((Boolean) v);
            case ValueKind._VK_LONG -> b.long_value((Integer) v);
            case ValueKind._VK_LONGLONG -> b.longlong_value((Long) v);
            case ValueKind._VK_DOUBLE -> b.double_value((Double) v);
            case ValueKind._VK_STRING -> b.string_value((String) v);
            default -> throw new IllegalArgumentException("unknown value kind " + kind.value());
        }
        return b;
    }

    /** A BasicValue for a Java value of the matching type. */
    public static BasicValue basic(Object v) {
        return switch (v) {
            case Boolean x -> basic(ValueKind.VK_BOOLEAN, x);
            case Integer x -> basic(ValueKind.VK_LONG, x);
            case Long x -> basic(ValueKind.VK_LONGLONG, x);
            case Double x -> basic(ValueKind.VK_DOUBLE, x);
            case String x -> basic(ValueKind.VK_STRING, x);
            default -> throw new IllegalArgumentException("no basic value for " + v.getClass().getName());
        };
    }
}
