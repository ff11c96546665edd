package macs.ofai.learning.io.internal;

import macs.ofai.learning.io.MediaType;
import java.lang.System.Logger.Level;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.ServiceConfigurationError;
import java.util.ServiceLoader;
import java.util.function.Function;

/**
 * Finds storage providers (writers and readers) through {@link ServiceLoader}, by media type and
 * package. A provider that cannot be loaded is skipped with a warning naming it, so one broken
 * plug-in does not disable storage.
 */
public final class StorageProviders {
    private static final System.Logger LOG = System.getLogger(StorageProviders.class.getName());

    private StorageProviders() {
    }

    /**
     * Every provider of {@code service} visible to the service's class loader, in class path
     * order.
     */
    public static <S> List<S> all(Class<S> service) {
        List<S> out = new ArrayList<>();
        Iterator<S> it = ServiceLoader.load(service, service.getClassLoader()).iterator();
        while (true) {
            try {
                if (!it.hasNext()) {
                    break;
                }
                out.add(it.next());
            } catch (ServiceConfigurationError e) {
                LOG.log(Level.WARNING, "skipping a " + service.getName() + " provider: " + e.getMessage());
            }
        }
        return out;
    }

    /**
     * The providers of {@code service} for {@code mediaType} in {@code packageName}.
     *
     * @param mediaType      as in {@link MediaType#normalize}
     * @param packageName    {@link MediaType#DEFAULT_PACKAGE} (or null/blank) for the built-ins in
     *                       {@code builtInPackage}; otherwise the exact Java package the provider
     *                       class must be in
     * @param builtInPackage the package of the built-in providers
     * @param mediaTypeOf    the provider's media type
     */
    public static <S> List<S> select(Class<S> service, String mediaType, String packageName,
                                     String builtInPackage, Function<S, String> mediaTypeOf) {
        String medium = MediaType.normalize(mediaType);
        String pkg = packageName == null || packageName.isBlank()
                || packageName.strip().equals(MediaType.DEFAULT_PACKAGE) ? builtInPackage : packageName.strip();
        List<S> out = new ArrayList<>();
        for (S s : all(service)) {
            if (s.getClass().getPackageName().equals(pkg) && MediaType.normalize(mediaTypeOf.apply(s)).equals(medium)) {
                out.add(s);
            }
        }
        return out;
    }
}
