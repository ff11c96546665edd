package macs.ofai.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.module.Configuration;
import java.lang.module.ModuleDescriptor;
import java.lang.module.ModuleFinder;
import java.lang.module.ModuleReference;
import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.ServiceLoader;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.data.GenericTrajectory;

/**
 * learning-core's module descriptor, loaded from the compiled classes into a module layer of its
 * own: it exports the API and SPI packages and nothing internal, and its services resolve on the
 * module path as they do on the class path.
 */
class ModuleDescriptorTest {

    private static final Set<String> API = Set.of(
            "macs.ofai.learning.channelExtraction", "macs.ofai.learning.characterisation",
            "macs.ofai.learning.clustering", "macs.ofai.learning.command", "macs.ofai.learning.comparison", "macs.ofai.learning.data",
            "macs.ofai.learning.data.types", "macs.ofai.learning.io", "macs.ofai.learning.io.applicationSpace",
            "macs.ofai.learning.io.applicationSpacesModule", "macs.ofai.learning.io.channelExtractor",
            "macs.ofai.learning.io.eventCharacteriser", "macs.ofai.learning.io.partitioner",
            "macs.ofai.learning.io.trajectory", "macs.ofai.learning.io.xml", "macs.ofai.learning.parameters",
            "macs.ofai.learning.partitioning");

    private static ModuleReference core() throws URISyntaxException {
        Path classes = Path.of(GenericTrajectory.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        return ModuleFinder.of(classes).find("macs.learning.core").orElseThrow(
                () -> new AssertionError("no module macs.learning.core in " + classes));
    }

    @Test
    void exportsTheApiAndSpiPackagesOnly() throws Exception {
        ModuleDescriptor d = core().descriptor();
        Set<String> exported = d.exports().stream().map(ModuleDescriptor.Exports::source)
                .collect(Collectors.toCollection(TreeSet::new));
        assertEquals(new TreeSet<>(API), exported);
        assertTrue(d.packages().contains("macs.ofai.learning.io.internal"), d.packages().toString());
        assertTrue(d.packages().contains("macs.ofai.learning.data.internal"), d.packages().toString());
        assertTrue(d.exports().stream().allMatch(e -> !e.isQualified()), "no qualified exports");
        assertTrue(d.opens().isEmpty(), "no open packages");
        assertEquals(Set.of("java.base", "java.xml", "jdk.incubator.vector"),
                d.requires().stream().map(ModuleDescriptor.Requires::name).collect(Collectors.toSet()),
                "learning-core depends on nothing but the JDK");
        // the Vector API is optional: the comparators fall back to scalar kernels without it
        assertTrue(d.requires().stream().filter(r -> r.name().equals("jdk.incubator.vector"))
                .allMatch(r -> r.modifiers().contains(ModuleDescriptor.Requires.Modifier.STATIC)),
                "jdk.incubator.vector is required static only");
    }

    @Test
    void theBuiltInsResolveAsServicesOnTheModulePath() throws Exception {
        ModuleReference ref = core();
        ModuleFinder finder = ModuleFinder.of(Path.of(ref.location().orElseThrow()));
        ModuleLayer boot = ModuleLayer.boot();
        Configuration cf = boot.configuration().resolveAndBind(finder, ModuleFinder.of(), Set.of("macs.learning.core"));
        ModuleLayer layer = boot.defineModulesWithOneLoader(cf, ClassLoader.getPlatformClassLoader());
        Module m = layer.findModule("macs.learning.core").orElseThrow();
        assertFalse(m.isExported("macs.ofai.learning.io.internal"));
        assertFalse(m.isExported("macs.ofai.learning.data.internal"));
        assertTrue(m.isExported("macs.ofai.learning.data"));

        Class<?> comparator = m.getClassLoader().loadClass(Comparator.class.getName());
        List<String> names = new ArrayList<>();
        for (Object c : ServiceLoader.load(layer, comparator)) {
            names.add((String) comparator.getMethod("getName").invoke(c));
        }
        assertEquals(List.of("java.lang.Double-Area", "java.lang.Double-Correlation", "macs.ofai.learning.data.types.Index",
                "macs.ofai.learning.data.types.Action", "macs.ofai.learning.data.types.ColorBlob",
                "macs.ofai.learning.data.types.Point2dFeature"), names);
    }
}
