package macs.ofai.learning.data.types;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.ServiceLoader;

/**
 * The data types the learning architecture knows, by stored name (canonical class name), filled
 * once from every {@link DataTypeProvider} on the class path.
 *
 * <p>This is the only way a stored file turns a type name into a class: a name outside the
 * registry is refused, so a file never makes the program load an arbitrary class.
 */
public final class DataTypeRegistry {
    private static final DataTypeRegistry DEFAULT = load(DataTypeRegistry.class.getClassLoader());

    private final Map<String, DataType<?>> byName;

    private DataTypeRegistry(Map<String, DataType<?>> byName) {
        this.byName = Collections.unmodifiableMap(byName);
    }

    /** The registry of the class path that loaded this class. */
    public static DataTypeRegistry getDefault() {
        return DEFAULT;
    }

    /** A registry of the providers visible to {@code loader}. */
    public static DataTypeRegistry load(ClassLoader loader) {
        Map<String, DataType<?>> m = new LinkedHashMap<>();
        for (DataType<?> t : new BuiltInDataTypes().dataTypes()) {
            m.put(t.name(), t);
        }
        for (DataTypeProvider p : ServiceLoader.load(DataTypeProvider.class, loader)) {
            if (p instanceof BuiltInDataTypes) {
                continue;
            }
            for (DataType<?> t : p.dataTypes()) {
                m.putIfAbsent(t.name(), t);
            }
        }
        return new DataTypeRegistry(m);
    }

    /** The type stored under {@code name}, if registered. */
    public Optional<DataType<?>> forName(String name) {
        return Optional.ofNullable(byName.get(name == null ? null : name.strip()));
    }

    /** The registered type of that class, if any. */
    @SuppressWarnings("unchecked")
    public <T> Optional<DataType<T>> forClass(Class<T> type) {
        return Optional.ofNullable((DataType<T>) byName.get(type.getCanonicalName()));
    }

    /** The names of every registered type. */
    public java.util.Set<String> names() {
        return byName.keySet();
    }
}
