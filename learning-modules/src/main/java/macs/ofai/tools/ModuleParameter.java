package macs.ofai.tools;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterSource;
import macs.ofai.learning.parameters.ParameterType;

/**
 * Declarations of the parameter type only modules have: classes a config names, loaded only from
 * the admitted packages ({@link AdmittedClasses}). Module URLs are declared by
 * {@code RmiEndpoints.ModuleURL.parameter}.
 */
public final class ModuleParameter {

    private ModuleParameter() {
    }

    /**
     * A class name, loaded (not initialised) from the project's or the admitted packages, that
     * must be a concrete {@code base}.
     */
    public static <T> Parameter<Class<? extends T>> className(String name, Class<T> base) {
        ParameterType<Class<? extends T>> type = new ParameterType<>("class (a " + base.getSimpleName() + ")",
                (text, n, source) -> {
                    if (!text.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
                        throw source.error(n, "'" + text + "' is not a class name");
                    }
                    return AdmittedClasses.load(text, base, provider(source), n);
                }, Class::getName);
        return Parameter.of(name, type);
    }

    private static ParameterProvider provider(ParameterSource source) {
        if (source instanceof ParameterProvider p) {
            return p;
        }
        throw new IllegalArgumentException("class parameters are read from a module's ParameterProvider, not "
                + source);
    }
}
