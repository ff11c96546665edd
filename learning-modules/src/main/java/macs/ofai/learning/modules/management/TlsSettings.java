package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.Set;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.tools.ModuleParameters;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/**
 * Where one host's TLS material lies (DESIGN.md section 9, security model): its PKCS12 key store
 * (its private key and the certificate the deployment's CA issued for it), the PKCS12 trust store
 * holding the deployment's CA certificate, where the password of both comes from (a file readable
 * by its owner only, or an environment variable; never a command line or a log), and an optional
 * file of denied certificate serial numbers.
 *
 * <p>Two ways to name them: the reserved parameters of an LAModule file ({@link #fromParameters},
 * paths relative to the config file), or a host folder as {@link DeploymentCertificates} makes it
 * ({@link #fromFolder}: {@value DeploymentCertificates#KEY_STORE}, {@value
 * DeploymentCertificates#TRUST_STORE}, {@value DeploymentCertificates#PASSWORD} and, where present,
 * {@value DeploymentCertificates#DENIED_SERIALS}). Nothing is read until {@link
 * DeploymentTls#load}.
 *
 * @param keyStore      the key store and how messages name it
 * @param trustStore    the trust store and how messages name it
 * @param passwordFile  the password file, or null where {@code passwordEnv} is used
 * @param passwordEnv   the environment variable holding the password, or null
 * @param passwordWhere how messages name the password's source
 * @param deniedSerials the deny list and how messages name it, or null for none
 */
public record TlsSettings(Named keyStore, Named trustStore, Path passwordFile, String passwordEnv,
        String passwordWhere, Named deniedSerials) {

    /** A file and the words that name it in messages ("config.xml line 9: parameter TlsKeyStore"). */
    public record Named(Path path, String where) {
    }

    /**
     * The TLS settings of an LAModule file's reserved parameters, or empty where it names none.
     *
     * @throws ParameterException naming file, line and parameter where some are given but not all
     *                            that are needed, or both password sources are
     */
    public static Optional<TlsSettings> fromParameters(ParameterProvider p) {
        List<Parameter<?>> tls = List.of(ModuleParameters.TLS_KEY_STORE, ModuleParameters.TLS_TRUST_STORE,
                ModuleParameters.TLS_PASSWORD_FILE, ModuleParameters.TLS_PASSWORD_ENV, ModuleParameters.TLS_DENIED_SERIALS);
        Optional<Parameter<?>> given = tls.stream().filter(t -> t.isGiven(p)).findFirst();
        if (given.isEmpty()) {
            return Optional.empty();
        }
        for (Parameter<Path> needed : List.of(ModuleParameters.TLS_KEY_STORE, ModuleParameters.TLS_TRUST_STORE)) {
            if (!needed.isGiven(p)) {
                throw p.error(given.get().name(), "TLS needs " + ModuleParameters.TLS_KEY_STORE.name() + ", "
                        + ModuleParameters.TLS_TRUST_STORE.name() + " and one of " + ModuleParameters.TLS_PASSWORD_FILE.name()
                        + " or " + ModuleParameters.TLS_PASSWORD_ENV.name() + "; " + needed.name() + " is missing");
            }
        }
        boolean file = ModuleParameters.TLS_PASSWORD_FILE.isGiven(p);
        boolean env = ModuleParameters.TLS_PASSWORD_ENV.isGiven(p);
        if (file == env) {
            throw p.error((file ? ModuleParameters.TLS_PASSWORD_ENV : ModuleParameters.TLS_KEY_STORE).name(),
                    "give the stores' password by exactly one of " + ModuleParameters.TLS_PASSWORD_FILE.name()
                            + " (a file) or " + ModuleParameters.TLS_PASSWORD_ENV.name() + " (an environment variable's name)");
        }
        Named denied = ModuleParameters.TLS_DENIED_SERIALS.isGiven(p) ? named(p, ModuleParameters.TLS_DENIED_SERIALS) : null;
        Parameter<?> passwordParameter = file ? ModuleParameters.TLS_PASSWORD_FILE : ModuleParameters.TLS_PASSWORD_ENV;
        return Optional.of(new TlsSettings(named(p, ModuleParameters.TLS_KEY_STORE),
                named(p, ModuleParameters.TLS_TRUST_STORE), file ? ModuleParameters.TLS_PASSWORD_FILE.get(p) : null,
                env ? ModuleParameters.TLS_PASSWORD_ENV.get(p) : null, where(p, passwordParameter.name()), denied));
    }

    /**
     * The TLS settings of a host folder made by {@link DeploymentCertificates}; its deny list is
     * used where the folder holds one.
     */
    public static TlsSettings fromFolder(Path folder) {
        Path f = folder.toAbsolutePath().normalize();
        Path denied = f.resolve(DeploymentCertificates.DENIED_SERIALS);
        return new TlsSettings(inFolder(f, DeploymentCertificates.KEY_STORE),
                inFolder(f, DeploymentCertificates.TRUST_STORE), f.resolve(DeploymentCertificates.PASSWORD), null,
                f.resolve(DeploymentCertificates.PASSWORD).toString(),
                Files.exists(denied) ? inFolder(f, DeploymentCertificates.DENIED_SERIALS) : null);
    }

    private static Named inFolder(Path folder, String name) {
        return new Named(folder.resolve(name), folder.resolve(name).toString());
    }

    private static Named named(ParameterProvider p, Parameter<Path> parameter) {
        return new Named(parameter.get(p), where(p, parameter.name()));
    }

    private static String where(ParameterProvider p, String name) {
        Path src = p.getSource();
        String file = src == null ? (p.getModuleID() == null ? "" : "module " + p.getModuleID() + ": ")
                : src + (p.lineOf(name) > 0 ? " line " + p.lineOf(name) : "") + ": ";
        return file + "parameter " + name;
    }

    /** The config parameter that names the password's source (null for a folder). */
    String passwordParameter() {
        if (passwordEnv != null) {
            return ModuleParameters.TLS_PASSWORD_ENV.name();
        }
        return passwordWhere.contains("parameter ") ? ModuleParameters.TLS_PASSWORD_FILE.name() : null;
    }

    /**
     * Reads the password: the first line of the password file (which no one but its owner may read),
     * or the environment variable's value. The caller clears the array after use.
     *
     * @throws TlsSetupException if the file is missing, open to others, empty or not UTF-8, or the
     *                           variable is unset or empty
     */
    char[] readPassword() throws TlsSetupException {
        String param = passwordParameter();
        if (passwordEnv != null) {
            String v = System.getenv(passwordEnv);
            if (v == null || v.isEmpty()) {
                throw new TlsSetupException(param, passwordWhere + ": environment variable " + passwordEnv
                        + " is not set or empty");
            }
            return v.toCharArray();
        }
        byte[] bytes;
        try {
            checkPrivate(passwordFile, passwordWhere, param);
            bytes = Files.readAllBytes(passwordFile);
        } catch (NoSuchFileException e) {
            throw new TlsSetupException(param, passwordWhere + ": no such password file " + passwordFile);
        } catch (IOException e) {
            throw new TlsSetupException(param, passwordWhere + ": cannot read " + passwordFile + ": " + e.getMessage(), e);
        }
        try {
            int end = 0;
            while (end < bytes.length && bytes[end] != '\n' && bytes[end] != '\r') {
                end++;
            }
            if (end == 0) {
                throw new TlsSetupException(param, passwordWhere + ": " + passwordFile + " is empty (its first line is the password)");
            }
            CharBuffer cb = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes, 0, end));
            char[] out = new char[cb.remaining()];
            cb.get(out);
            Arrays.fill(cb.array(), '\0');
            return out;
        } catch (CharacterCodingException e) {
            throw new TlsSetupException(param, passwordWhere + ": " + passwordFile + " is not UTF-8 text");
        } finally {
            Arrays.fill(bytes, (byte) 0);
        }
    }

    /**
     * Refuses a file that its group or others may read or write (where the file system knows POSIX
     * permissions): a private key or password open to every user of a host is no secret. It must
     * also pass {@link #checkTrusted}.
     */
    static void checkPrivate(Path file, String where, String parameter) throws IOException, TlsSetupException {
        PosixFileAttributeView view = Files.getFileAttributeView(file, PosixFileAttributeView.class);
        if (view == null) {
            return;
        }
        Set<PosixFilePermission> perms = view.readAttributes().permissions();
        for (PosixFilePermission open : new PosixFilePermission[] {PosixFilePermission.GROUP_READ,
            PosixFilePermission.GROUP_WRITE, PosixFilePermission.OTHERS_READ, PosixFilePermission.OTHERS_WRITE}) {
            if (perms.contains(open)) {
                throw new TlsSetupException(parameter, where + ": " + file + " may be read or written by others ("
                        + java.nio.file.attribute.PosixFilePermissions.toString(perms) + "): chmod 600 " + file);
            }
        }
        checkTrusted(file, where, parameter);
    }

    /**
     * Refuses trust material that someone else could have changed (where the file system knows
     * POSIX permissions): a file not owned by the user this process runs as, or that its group or
     * others may write, or in a folder that they may write (they could put another file in its
     * place). Whoever can write a trust store can add a CA of their own.
     */
    static void checkTrusted(Path file, String where, String parameter) throws IOException, TlsSetupException {
        PosixFileAttributeView view = Files.getFileAttributeView(file, PosixFileAttributeView.class);
        if (view == null) {
            return;
        }
        var attributes = view.readAttributes();
        Set<PosixFilePermission> perms = attributes.permissions();
        if (perms.contains(PosixFilePermission.GROUP_WRITE) || perms.contains(PosixFilePermission.OTHERS_WRITE)) {
            throw new TlsSetupException(parameter, where + ": " + file + " may be written by others ("
                    + java.nio.file.attribute.PosixFilePermissions.toString(perms) + "): chmod go-w " + file);
        }
        Object owner = uid(file);
        java.util.OptionalInt own = LocalPeers.ownUid();
        Object self = own.isPresent() ? (Object) own.getAsInt() : null;
        if (owner != null && self != null && !owner.equals(self)) {
            throw new TlsSetupException(parameter, where + ": " + file + " belongs to " + attributes.owner().getName()
                    + " (uid " + owner + "), not to the user this program runs as (uid " + self + "): chown it, or"
                    + " run as its owner");
        }
        Path folder = file.toAbsolutePath().getParent();
        if (folder != null) {
            Set<PosixFilePermission> fp = Files.getPosixFilePermissions(folder);
            if (fp.contains(PosixFilePermission.GROUP_WRITE) || fp.contains(PosixFilePermission.OTHERS_WRITE)) {
                throw new TlsSetupException(parameter, where + ": the folder " + folder + " of " + file
                        + " may be written by others (" + java.nio.file.attribute.PosixFilePermissions.toString(fp)
                        + "): they could put a file of their own in its place; chmod go-w " + folder);
            }
        }
    }

    private static Object uid(Path p) {
        try {
            return Files.getAttribute(p, "unix:uid", java.nio.file.LinkOption.NOFOLLOW_LINKS);
        } catch (IOException | UnsupportedOperationException | IllegalArgumentException e) {
            return null;
        }
    }
}
