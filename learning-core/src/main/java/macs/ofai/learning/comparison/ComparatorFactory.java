package macs.ofai.learning.comparison;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.ServiceLoader;
import java.util.Set;
import java.util.TreeSet;

/**
 * Finds the comparators of each data type (spec 2.4, 5.1.1): every {@link Comparator} listed in a
 * {@code META-INF/services/macs.ofai.learning.comparison.Comparator} file on the class path. The
 * built-ins live in {@code macs.ofai.learning.comparison}; a module's config may admit further
 * packages, whose comparators are then taken too (and only those of the admitted packages
 * besides the built-ins).
 */
public final class ComparatorFactory {
    /** The package of the built-in comparators. */
    public static final String DEFAULT_PACKAGE = "macs.ofai.learning.comparison";

    private static final ComparatorFactory DEFAULT = new ComparatorFactory(
            ComparatorFactory.class.getClassLoader(), Set.of());

    private final Map<String, Comparator<?>> byName = new LinkedHashMap<>();

    /**
     * The comparators visible to {@code loader} that are in the default package or in one of
     * {@code extraPackages}.
     */
    public ComparatorFactory(ClassLoader loader, Set<String> extraPackages) {
        for (Comparator<?> c : ServiceLoader.load(Comparator.class, loader)) {
            String pkg = c.getClass().getPackageName();
            if (pkg.equals(DEFAULT_PACKAGE) || extraPackages.contains(pkg)) {
                Comparator<?> old = byName.putIfAbsent(c.getName(), c);
                if (old != null && old.getClass() != c.getClass()) {
                    throw new IllegalStateException("two comparators named '" + c.getName() + "': "
                            + old.getClass().getName() + " and " + c.getClass().getName());
                }
            }
        }
    }

    /** The comparators of the class path's built-in package. */
    public static ComparatorFactory getDefault() {
        return DEFAULT;
    }

    /** The comparators for trajectories of {@code type}, in name order; empty where there is none. */
    @SuppressWarnings("unchecked")
    public <T> List<Comparator<T>> getComparators(Class<T> type) {
        List<Comparator<T>> out = new ArrayList<>();
        for (String name : new TreeSet<>(byName.keySet())) {
            Comparator<?> c = byName.get(name);
            if (c.getType() == type) {
                out.add((Comparator<T>) c);
            }
        }
        return out;
    }

    /** The comparator of that display name. */
    public Optional<Comparator<?>> forName(String name) {
        return Optional.ofNullable(byName.get(name));
    }

    /** Every comparator by name. */
    public Map<String, Comparator<?>> all() {
        return Collections.unmodifiableMap(byName);
    }
}
