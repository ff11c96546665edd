package macs.ofai.tools;

import java.util.ArrayList;
import java.util.List;

/**
 * Loads the classes a config names (a module's Type, a Partitioner, a ChannelExtractor, …) only
 * from the project's packages ({@code macs.ofai}) or from the packages the config admits with
 * parameter {@code AdmittedPackages} (DESIGN.md section 9): a config never makes a JVM load an
 * arbitrary class. A package may be admitted only outside the JDK's and the platform's
 * namespaces ({@link SerialFilter#checkAdmissible}: not {@code java}, {@code javax}, {@code jdk},
 * {@code sun}, {@code com.sun}, {@code org.w3c}, {@code org.xml}, {@code org.omg}, …, nor a
 * prefix of one such as {@code com} or {@code org}); anything else is a config error naming the
 * parameter, found by {@code ModuleManager -r}.
 */
public final class AdmittedClasses {

    private AdmittedClasses() {
    }

    /** The package prefixes {@code p} may name classes from. */
    public static List<String> admittedPrefixes(ParameterProvider p) {
        List<String> out = new ArrayList<>();
        out.add("macs.ofai.");
        for (String item : ModuleParameters.ADMITTED_PACKAGES.find(p).orElse(List.of())) {
            for (String pkg : item.split("\\s+")) {
                if (pkg.isBlank()) {
                    continue;
                }
                try {
                    out.add(SerialFilter.checkAdmissible(pkg) + ".");
                } catch (IllegalArgumentException e) {
                    throw p.error(ModuleParameters.ADMITTED_PACKAGES.name(), e.getMessage());
                }
            }
        }
        return out;
    }

    /** Whether {@code className} lies in one of the packages {@code p} admits. */
    public static boolean isAdmitted(String className, ParameterProvider p) {
        for (String prefix : admittedPrefixes(p)) {
            if (className.startsWith(prefix)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The class named by {@code className} (the value of {@code parameter}, or of the Type element
     * where {@code parameter} is "Type"), loaded without being initialised, checked to be a
     * {@code required}.
     *
     * @throws ParameterException if it is outside the admitted packages, unknown or of the wrong kind
     */
    public static <T> Class<? extends T> load(String className, Class<T> required, ParameterProvider p,
            String parameter) {
        String name = className.strip();
        if (!isAdmitted(name, p)) {
            throw p.error(parameter, "class " + name + " is outside the project's packages (macs.ofai) and"
                    + " those admitted by parameter " + ModuleParameters.ADMITTED_PACKAGES.name());
        }
        Class<?> c;
        try {
            c = Class.forName(name, false, AdmittedClasses.class.getClassLoader());
        } catch (ClassNotFoundException | LinkageError e) {
            throw p.error(parameter, "unknown class " + name, e);
        }
        if (!required.isAssignableFrom(c)) {
            throw p.error(parameter, "class " + name + " is not a " + required.getName());
        }
        if (c.isInterface() || java.lang.reflect.Modifier.isAbstract(c.getModifiers())) {
            throw p.error(parameter, "class " + name + " is abstract and cannot be created");
        }
        return c.asSubclass(required);
    }

    /**
     * A new instance of {@code c}: through its constructor taking {@code argType} where it has
     * one (passing {@code arg}), else its no-argument constructor.
     *
     * @throws ParameterException naming {@code parameter} if neither exists or construction failed
     */
    public static <T> T instantiate(Class<? extends T> c, Class<?> argType, Object arg, ParameterProvider p,
            String parameter) {
        try {
            if (argType != null) {
                try {
                    return c.getConstructor(argType).newInstance(arg);
                } catch (NoSuchMethodException e) {
                    // fall back to the no-argument constructor
                }
            }
            return c.getConstructor().newInstance();
        } catch (NoSuchMethodException e) {
            throw p.error(parameter, "class " + c.getName() + " has no public constructor "
                    + (argType != null ? "(" + argType.getSimpleName() + ") or " : "") + "()");
        } catch (java.lang.reflect.InvocationTargetException e) {
            throw p.error(parameter, "creating " + c.getName() + " failed: " + e.getCause(), e.getCause());
        } catch (ReflectiveOperationException e) {
            throw p.error(parameter, "creating " + c.getName() + " failed: " + e, e);
        }
    }
}
