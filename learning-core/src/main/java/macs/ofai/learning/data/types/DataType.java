package macs.ofai.learning.data.types;

import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.util.Objects;
import java.util.function.Function;

/**
 * A registered basic data type (spec 2.2.1): its class, the name stored in files (the canonical
 * class name), and how a stored string becomes a value again.
 *
 * @param <T> the type
 */
public final class DataType<T> {
    private final Class<T> type;
    private final Function<String, T> parser;

    private DataType(Class<T> type, Function<String, T> parser) {
        this.type = type;
        this.parser = parser;
    }

    /** A type parsed by the given function (for the JDK's boxes, where a fast parser exists). */
    public static <T> DataType<T> of(Class<T> type, Function<String, T> parser) {
        return new DataType<>(Objects.requireNonNull(type), Objects.requireNonNull(parser));
    }

    /**
     * A type parsed by its public {@code String} constructor, as spec 2.2.1 requires of every basic
     * data type.
     *
     * @throws IllegalArgumentException if the class has no such constructor
     */
    public static <T> DataType<T> ofStringConstructor(Class<T> type) {
        Constructor<T> c;
        try {
            c = type.getConstructor(String.class);
        } catch (NoSuchMethodException e) {
            throw new IllegalArgumentException(type.getName()
                    + " has no public String constructor and cannot be a basic data type (spec 2.2.1)");
        }
        return new DataType<>(type, s -> {
            try {
                return c.newInstance(s);
            } catch (InvocationTargetException e) {
                Throwable cause = e.getCause();
                throw new IllegalArgumentException("not a " + type.getName() + ": '" + s + "'"
                        + (cause != null && cause.getMessage() != null ? " (" + cause.getMessage() + ")" : ""), cause);
            } catch (ReflectiveOperationException e) {
                throw new IllegalStateException("cannot construct " + type.getName(), e);
            }
        });
    }

    public Class<T> type() {
        return type;
    }

    /** The name written into files: the canonical class name. */
    public String name() {
        return type.getCanonicalName();
    }

    /**
     * The value of a stored string.
     *
     * @throws IllegalArgumentException if it is not a value of this type
     */
    public T parse(String s) {
        return parser.apply(s);
    }

    /** The stored string of a value: its {@code toString()}. */
    public String format(T value) {
        return value.toString();
    }

    @Override
    public String toString() {
        return "DataType[" + name() + "]";
    }
}
