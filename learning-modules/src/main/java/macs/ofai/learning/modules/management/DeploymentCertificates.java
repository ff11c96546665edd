package macs.ofai.learning.modules.management;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.math.BigInteger;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.SecureRandom;
import java.security.cert.CertificateException;
import java.security.cert.CertificateFactory;
import java.security.cert.X509Certificate;
import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.Base64;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.io.AtomicFile;

/**
 * Makes a deployment's certificates with the JDK's keytool (DESIGN.md section 9): one CA of the
 * deployment, and for each host a folder holding a PKCS12 key store (an EC P-256 key and the
 * certificate the CA issued for it, naming the host's addresses and DNS names, for server and
 * client authentication), a PKCS12 trust store holding the CA certificate, the password of both
 * and a copy of the deny list. Revokes a host by putting the serials of its certificates on the
 * deny list, or (for a clean cut) makes a new CA.
 *
 * <pre>
 * DeploymentCertificates &lt;dir&gt; ca [--name &lt;deployment&gt;] [--days 3650] [--renew]
 * DeploymentCertificates &lt;dir&gt; host &lt;host&gt; &lt;address or DNS name&gt;... [--days 730] [--renew] [--valid-from &lt;date&gt;]
 * DeploymentCertificates &lt;dir&gt; revoke &lt;host&gt;
 * DeploymentCertificates &lt;dir&gt; list
 * DeploymentCertificates --deployment &lt;deployment.xml&gt; [--out &lt;dir&gt;]
 * </pre>
 *
 * <p>{@code --deployment} (what {@code bin/architecture certs} runs) makes what a deployment file's
 * hosts need: the CA where there is none, named after the deployment, and a folder for every
 * {@code Host} that has none, its certificate naming the host's address; existing host folders are
 * kept. The folder defaults to {@code var/certs/<deployment name>} beside the deployment's logs'
 * {@code var} ({@code ../../var/certs/<name>} from the deployment file). It then prints, for each
 * host, the parameters its modules' LAModule files take.
 *
 * <p>Layout of {@code <dir>}: {@code ca/} (the CA's key store and password, which never leave the
 * machine that makes certificates; {@code ca/ca.pem}, the CA certificate; {@code ca/issued.tsv},
 * every certificate issued: serial, host, end of validity, subject), {@value #DENIED_SERIALS} (the
 * deny list), and one folder per host ({@value #KEY_STORE}, {@value #TRUST_STORE}, {@value
 * #PASSWORD}, {@value #DENIED_SERIALS}) to be copied to that host and named by its LAModule files
 * (TlsKeyStore, TlsTrustStore, TlsPasswordFile, TlsDeniedSerials) or by a command's {@code --tls}.
 * Private files (key stores, passwords) are mode 0600 in folders of mode 0700; passwords are random
 * (144 bits) and reach keytool through its environment, never its command line.
 *
 * <p>Nothing is replaced unless named: {@code ca} refuses an existing CA without {@code --renew},
 * {@code host} an existing host folder without {@code --renew}; what they replace is kept beside
 * as {@code <name>.replaced-<UTC time>}. A host folder is built in a staging folder and renamed
 * into place, so it is whole or absent. {@code --valid-from} takes keytool's {@code -startdate}
 * forms ({@code -10d}, {@code 2026/01/31}); with a short {@code --days} it makes a certificate that
 * has already expired, for tests.
 *
 * <p>Exit status: 0 success, 1 failure (the message names the path), 2 wrong usage.
 */
public final class DeploymentCertificates {

    /** A host folder's key store. */
    public static final String KEY_STORE = "keystore.p12";
    /** A host folder's trust store. */
    public static final String TRUST_STORE = "truststore.p12";
    /** A host folder's password file (first line: the password of both stores). */
    public static final String PASSWORD = "password";
    /** The deny list, in the deployment folder and in each host folder. */
    public static final String DENIED_SERIALS = "denied-serials.txt";
    /** The CA's folder in the deployment folder. */
    public static final String CA = "ca";

    /** Validity of a new CA, days. */
    public static final int CA_DAYS = 3650;
    /** Validity of a host's certificate, days. */
    public static final int HOST_DAYS = 730;

    private static final String CA_KEY_STORE = "ca.p12";
    private static final String CA_CERT = "ca.pem";
    private static final String ISSUED = "issued.tsv";
    private static final String CA_ALIAS = "deployment-ca";
    private static final String STORE_PASS = "MACS_STORE_PASSWORD";
    private static final String CA_PASS = "MACS_CA_PASSWORD";
    private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyyMMdd'T'HHmmss'Z'")
            .withZone(ZoneOffset.UTC);
    private static final CommandLine.Option NAME = CommandLine.Option.value("--name", "<deployment>",
            "the CA's name (default: the folder's name)");
    private static final CommandLine.Option CA_VALIDITY = CommandLine.Option.value("--days", "N", "[0-9]{1,5}",
            "how long it is valid (default " + CA_DAYS + " for the CA, " + HOST_DAYS + " for a host)");
    private static final CommandLine.Option HOST_VALIDITY = CommandLine.Option.value("--days", "N", "[0-9]{1,5}",
            "how long it is valid (default " + HOST_DAYS + ")");
    private static final CommandLine.Option RENEW = CommandLine.Option.flag("--renew",
            "make it again where it exists (the old one stays valid until revoked)");
    private static final CommandLine.Option VALID_FROM = CommandLine.Option.value("--valid-from", "<date>",
            "valid from then: keytool's -startdate form (yyyy/MM/dd HH:mm:ss, or -1d), default now");
    private static final CommandLine.Option DEPLOYMENT = CommandLine.Option.value("--deployment", "<deployment.xml>",
            "a CA and a host folder for every Host of the deployment, where missing").asRequired();
    private static final CommandLine.Option OUT = CommandLine.Option.value("--out", "<dir>",
            "where (default var/certs/<deployment>)");
    /** The sub-commands of {@code DeploymentCertificates <dir>}, declared once: parsing and usage come from here. */
    static final List<CommandLine> COMMANDS = List.of(
            CommandLine.of("ca", List.of(NAME, CA_VALIDITY, RENEW), List.of()),
            CommandLine.of("host", List.of(HOST_VALIDITY, RENEW, VALID_FROM), List.of("<host>", "<address or DNS name>...")),
            CommandLine.of("revoke", List.of(), List.of("<host>")),
            CommandLine.of("list", List.of(), List.of()));
    /** {@code DeploymentCertificates --deployment}. */
    static final CommandLine FOR_DEPLOYMENT = CommandLine.of("DeploymentCertificates", List.of(DEPLOYMENT, OUT), List.of());

    private static final String USAGE = usage();

    private static String usage() {
        StringBuilder b = new StringBuilder();
        for (CommandLine c : COMMANDS) {
            b.append(c.usage(b.isEmpty() ? "usage: DeploymentCertificates <dir> " : "       DeploymentCertificates <dir> ",
                    "                                    ")).append('\n');
        }
        List<CommandLine> all = new ArrayList<>(COMMANDS);
        all.add(FOR_DEPLOYMENT);
        return b.append(FOR_DEPLOYMENT.usage("       ", "                              ")).append('\n')
                .append(CommandLine.help(all)).toString();
    }

    private final Path dir;
    private final Path keytool;

    /** The certificates of the deployment folder {@code dir}, made with the running JDK's keytool. */
    public DeploymentCertificates(Path dir) {
        this.dir = dir.toAbsolutePath().normalize();
        this.keytool = Path.of(System.getProperty("java.home"), "bin", "keytool");
    }

    /** The folder of host {@code host}. */
    public Path hostFolder(String host) {
        return dir.resolve(host);
    }

    /** The deployment's deny list. */
    public Path deniedSerials() {
        return dir.resolve(DENIED_SERIALS);
    }

    /** The CA certificate (PEM). */
    public Path caCertificate() {
        return dir.resolve(CA).resolve(CA_CERT);
    }

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /** Runs the command; @return the exit status */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        List<String> all = List.of(args);
        if (all.isEmpty() || all.get(0).startsWith("-")) {
            return forDeployment(all, out, err);
        }
        if (all.size() < 2) {
            err.println("DeploymentCertificates: give a sub-command after " + all.get(0) + "\n" + USAGE);
            return 2;
        }
        CommandLine declared = COMMANDS.stream().filter(c -> c.name().equals(args[1])).findFirst().orElse(null);
        if (declared == null) {
            err.println("DeploymentCertificates: unknown command '" + args[1] + "'\n" + USAGE);
            return 2;
        }
        CommandLine.Parsed p;
        try {
            p = declared.parse(all.subList(2, all.size()));
        } catch (CommandLine.UsageException e) {
            err.println("DeploymentCertificates: " + e.getMessage() + "\n" + USAGE);
            return 2;
        }
        if (p.help()) {
            out.println(USAGE);
            return 0;
        }
        DeploymentCertificates certs = new DeploymentCertificates(Path.of(args[0]));
        try {
            switch (declared.name()) {
                case "ca" -> {
                    String name = p.value(NAME.name()).orElse(certs.dir.getFileName().toString());
                    int days = Integer.parseInt(p.value(CA_VALIDITY.name()).orElse(Integer.toString(CA_DAYS)));
                    X509Certificate ca = certs.createCa(name, days, p.has(RENEW.name()));
                    out.println("made CA " + ca.getSubjectX500Principal().getName() + " valid until "
                            + ca.getNotAfter().toInstant() + " in " + certs.dir.resolve(CA)
                            + " (keep that folder on this machine only)");
                }
                case "host" -> {
                    int days = Integer.parseInt(p.value(HOST_VALIDITY.name()).orElse(Integer.toString(HOST_DAYS)));
                    String host = p.argument("<host>").orElseThrow();
                    List<String> names = p.arguments("<address or DNS name>");
                    X509Certificate c = certs.createHost(host, names, days, p.value(VALID_FROM.name()).orElse(null),
                            p.has(RENEW.name()));
                    out.println("made " + certs.hostFolder(host) + ": " + c.getSubjectX500Principal().getName()
                            + " serial " + c.getSerialNumber().toString(16) + " for " + String.join(", ", names)
                            + ", valid until " + c.getNotAfter().toInstant() + "; copy the folder to that host");
                }
                case "revoke" -> {
                    String host = p.argument("<host>").orElseThrow();
                    Set<BigInteger> serials = certs.revoke(host);
                    out.println("denied " + serials.size() + " certificate(s) of " + host + " in " + certs.deniedSerials()
                            + " and every host folder's copy; give the new list to every host (modules re-read it)");
                }
                case "list" -> certs.list(out);
                default -> throw new IllegalStateException("a declared command without its case: " + declared.name());
            }
            return 0;
        } catch (IllegalArgumentException e) {
            err.println("DeploymentCertificates: " + e.getMessage());
            err.println(USAGE);
            return 2;
        } catch (CertificatesException e) {
            err.println("DeploymentCertificates: " + e.getMessage());
            return 1;
        }
    }

    private static int forDeployment(List<String> args, PrintStream out, PrintStream err) {
        CommandLine.Parsed p;
        try {
            p = FOR_DEPLOYMENT.parse(args);
        } catch (CommandLine.UsageException e) {
            err.println(e.getMessage() + "\n" + USAGE);
            return 2;
        }
        if (p.help()) {
            out.println(USAGE);
            return 0;
        }
        Deployment d;
        try {
            d = DeploymentReader.read(Path.of(p.value(DEPLOYMENT.name()).orElseThrow()));
        } catch (ModuleConfigException e) {
            err.println(e.getMessage());
            return 1;
        }
        Path dir = p.value(OUT.name()).map(Path::of).orElse(defaultFolder(d));
        try {
            ensure(d, dir, out);
            return 0;
        } catch (CertificatesException e) {
            err.println("DeploymentCertificates: " + e.getMessage());
            return 1;
        }
    }

    /** The default certificate folder of a deployment: {@code ../../var/certs/<name>} from its file. */
    public static Path defaultFolder(Deployment d) {
        return d.file().toAbsolutePath().getParent().resolve("../../var/certs").resolve(d.name()).normalize();
    }

    /**
     * Makes what the hosts of {@code d} need in {@code dir}: the CA where there is none, a folder
     * for each host without one (existing ones are kept); prints what was made and, per host, the
     * TLS parameters of its modules' LAModule files.
     *
     * @throws CertificatesException as {@link #createCa} and {@link #createHost}
     */
    public static void ensure(Deployment d, Path dir, PrintStream out) throws CertificatesException {
        DeploymentCertificates certs = new DeploymentCertificates(dir);
        if (d.hosts().isEmpty()) {
            out.println(d.file() + ": the deployment names no Host: on one machine, over loopback, it needs no"
                    + " certificates");
            return;
        }
        if (!Files.exists(dir.resolve(CA).resolve(CA_KEY_STORE))) {
            X509Certificate ca = certs.createCa(d.name(), CA_DAYS, false);
            out.println("made CA " + ca.getSubjectX500Principal().getName() + " in " + dir.resolve(CA)
                    + " (keep that folder on this machine only)");
        }
        for (Map.Entry<String, String> h : d.hosts().entrySet()) {
            Path folder = certs.hostFolder(h.getKey());
            if (Files.exists(folder)) {
                out.println("kept " + folder + " (renew with: DeploymentCertificates " + dir + " host " + h.getKey()
                        + " " + h.getValue() + " --renew)");
            } else {
                X509Certificate c = certs.createHost(h.getKey(), List.of(h.getValue()), HOST_DAYS, null, false);
                out.println("made " + folder + " for " + h.getValue() + ", serial " + c.getSerialNumber().toString(16)
                        + ", valid until " + c.getNotAfter().toInstant() + "; copy it to host " + h.getKey());
            }
            for (Deployment.Process p : d.on(h.getKey())) {
                if (p instanceof Deployment.Module m) {
                    Path configDir = m.config().file().toAbsolutePath().getParent();
                    Path rel = configDir.relativize(folder.toAbsolutePath());
                    out.println("  " + m.config().file() + " (on " + h.getKey() + ") takes:");
                    for (String[] param : new String[][] {{"TlsKeyStore", KEY_STORE}, {"TlsTrustStore", TRUST_STORE},
                        {"TlsPasswordFile", PASSWORD}, {"TlsDeniedSerials", DENIED_SERIALS}}) {
                        out.println("    <Parameter name=\"" + param[0] + "\">" + rel.resolve(param[1]) + "</Parameter>");
                    }
                }
            }
        }
    }

    /**
     * Makes the deployment's CA (a self-signed EC P-256 certificate, CA:true with path length 0,
     * for signing certificates only), and an empty deny list where there is none.
     *
     * @param name  the deployment's name, in the CA's subject
     * @param days  validity
     * @param renew whether an existing CA may be replaced (it is kept as {@code ca.replaced-<time>})
     * @return the CA certificate
     * @throws CertificatesException if a CA exists and {@code renew} is false, or keytool fails
     */
    public X509Certificate createCa(String name, int days, boolean renew) throws CertificatesException {
        checkDays(days);
        if (name.isBlank() || !name.matches("[\\w .@-]{1,64}")) {
            throw new CertificatesException("deployment name '" + name + "': letters, digits, space, . @ - _ only");
        }
        Path ca = dir.resolve(CA);
        if (Files.exists(ca) && !renew) {
            throw new CertificatesException(ca + " exists: the deployment has a CA (give --renew to make a new one;"
                    + " every host then needs a new certificate)");
        }
        Path staging = staging(CA);
        try {
            char[] pass = newPassword();
            writePrivate(staging.resolve(PASSWORD), new String(pass) + "\n");
            Map<String, String> env = Map.of(CA_PASS, new String(pass));
            keytool(env, "-genkeypair", "-keystore", staging.resolve(CA_KEY_STORE).toString(), "-storetype", "PKCS12",
                    "-storepass:env", CA_PASS, "-alias", CA_ALIAS, "-keyalg", "EC", "-groupname", "secp256r1",
                    "-sigalg", "SHA256withECDSA", "-dname", "CN=" + name + " deployment CA", "-validity",
                    Integer.toString(days), "-ext", "bc:c=ca:true,pathlen:0", "-ext", "ku:c=keyCertSign,cRLSign");
            keytool(env, "-exportcert", "-keystore", staging.resolve(CA_KEY_STORE).toString(), "-storepass:env", CA_PASS,
                    "-alias", CA_ALIAS, "-rfc", "-file", staging.resolve(CA_CERT).toString());
            makePrivate(staging.resolve(CA_KEY_STORE));
            setMode(staging.resolve(CA_CERT), "rw-r--r--");
            if (Files.exists(ca.resolve(ISSUED))) {
                Files.copy(ca.resolve(ISSUED), staging.resolve(ISSUED));
                setMode(staging.resolve(ISSUED), "rw-r--r--");
            }
            Path denied = deniedSerials();
            if (!Files.exists(denied)) {
                writeAtomically(denied, "# Certificate serials (hexadecimal) refused by every host of this deployment;"
                        + " DeploymentCertificates revoke <host> adds to it.\n");
            }
            swapIn(staging, ca, renew);
            return readCertificate(ca.resolve(CA_CERT));
        } catch (IOException e) {
            deleteStaging(staging);
            throw new CertificatesException("making the CA in " + ca + " failed: " + e, e);
        } catch (CertificatesException e) {
            deleteStaging(staging);
            throw e;
        }
    }

    /**
     * Makes the folder of host {@code host}: a new key, a certificate the CA signs for it naming
     * {@code names} (IP addresses and DNS names), its trust store and password, a copy of the deny
     * list.
     *
     * @param from  keytool's {@code -startdate} (null: now)
     * @param renew whether an existing folder may be replaced (it is kept as {@code <host>.replaced-<time>})
     * @return the certificate issued
     * @throws CertificatesException for a bad host name or address, a missing CA, an existing
     *                               folder without {@code renew}, or a keytool failure
     */
    public X509Certificate createHost(String host, List<String> names, int days, String from, boolean renew)
            throws CertificatesException {
        checkDays(days);
        checkHostName(host);
        List<String> san = new ArrayList<>();
        for (String n : names) {
            san.add(sanEntry(n));
        }
        Path ca = dir.resolve(CA);
        if (!Files.exists(ca.resolve(CA_KEY_STORE))) {
            throw new CertificatesException(ca.resolve(CA_KEY_STORE) + ": the deployment has no CA yet (run: ca)");
        }
        Path target = hostFolder(host);
        if (Files.exists(target) && !renew) {
            throw new CertificatesException(target + " exists (give --renew to issue a new certificate; the old"
                    + " folder is kept beside)");
        }
        Path staging = staging(host);
        try {
            char[] pass = newPassword();
            String caPass = Files.readAllLines(ca.resolve(PASSWORD), StandardCharsets.UTF_8).get(0);
            writePrivate(staging.resolve(PASSWORD), new String(pass) + "\n");
            Map<String, String> env = Map.of(STORE_PASS, new String(pass), CA_PASS, caPass);
            String ks = staging.resolve(KEY_STORE).toString();
            Path csr = staging.resolve("request.csr");
            Path issued = staging.resolve("certificate.pem");
            keytool(env, "-genkeypair", "-keystore", ks, "-storetype", "PKCS12", "-storepass:env", STORE_PASS, "-alias",
                    host, "-keyalg", "EC", "-groupname", "secp256r1", "-sigalg", "SHA256withECDSA", "-dname",
                    "CN=" + host, "-validity", Integer.toString(days));
            keytool(env, "-certreq", "-keystore", ks, "-storepass:env", STORE_PASS, "-alias", host, "-file",
                    csr.toString());
            List<String> gencert = new ArrayList<>(List.of("-gencert", "-keystore", ca.resolve(CA_KEY_STORE).toString(),
                    "-storepass:env", CA_PASS, "-alias", CA_ALIAS, "-infile", csr.toString(), "-outfile", issued.toString(),
                    "-rfc", "-sigalg", "SHA256withECDSA", "-validity", Integer.toString(days), "-ext",
                    "san=" + String.join(",", san), "-ext", "eku=serverAuth,clientAuth", "-ext", "ku:c=digitalSignature",
                    "-ext", "bc:c=ca:false"));
            if (from != null) {
                gencert.add("-startdate");
                gencert.add(from);
            }
            keytool(env, gencert.toArray(String[]::new));
            String caPem = ca.resolve(CA_CERT).toString();
            keytool(env, "-importcert", "-noprompt", "-keystore", ks, "-storepass:env", STORE_PASS, "-alias", CA_ALIAS,
                    "-file", caPem);
            keytool(env, "-importcert", "-noprompt", "-keystore", ks, "-storepass:env", STORE_PASS, "-alias", host,
                    "-file", issued.toString());
            keytool(env, "-delete", "-keystore", ks, "-storepass:env", STORE_PASS, "-alias", CA_ALIAS);
            keytool(env, "-importcert", "-noprompt", "-keystore", staging.resolve(TRUST_STORE).toString(), "-storetype",
                    "PKCS12", "-storepass:env", STORE_PASS, "-alias", CA_ALIAS, "-file", caPem);
            X509Certificate cert = readCertificate(issued);
            Files.delete(csr);
            Files.delete(issued);
            makePrivate(staging.resolve(KEY_STORE));
            setMode(staging.resolve(TRUST_STORE), "rw-r--r--"); // keytool leaves the umask's mode
            Files.copy(deniedSerials(), staging.resolve(DENIED_SERIALS));
            setMode(staging.resolve(DENIED_SERIALS), "rw-r--r--");
            swapIn(staging, target, renew);
            Files.writeString(ca.resolve(ISSUED), cert.getSerialNumber().toString(16) + "\t" + host + "\t"
                    + cert.getNotAfter().toInstant() + "\t" + cert.getSubjectX500Principal().getName() + "\n",
                    StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
            setMode(ca.resolve(ISSUED), "rw-r--r--");
            return cert;
        } catch (IOException e) {
            deleteStaging(staging);
            throw new CertificatesException("making " + target + " failed: " + e, e);
        } catch (CertificatesException e) {
            deleteStaging(staging);
            throw e;
        }
    }

    /**
     * Denies every certificate ever issued to {@code host} (by the record in {@code ca/issued.tsv}):
     * their serials go on the deployment's deny list and on every host folder's copy (each
     * replaced atomically). A module re-reads its list when the file changes.
     *
     * @return the serials denied
     * @throws CertificatesException if no certificate was issued to that host, or a file cannot be written
     */
    public Set<BigInteger> revoke(String host) throws CertificatesException {
        checkHostName(host);
        Set<BigInteger> serials = new TreeSet<>();
        for (String[] row : issued()) {
            if (row[1].equals(host)) {
                serials.add(new BigInteger(row[0], 16));
            }
        }
        if (serials.isEmpty()) {
            throw new CertificatesException(dir.resolve(CA).resolve(ISSUED) + ": no certificate was issued to '" + host + "'");
        }
        try {
            String old = Files.exists(deniedSerials()) ? Files.readString(deniedSerials(), StandardCharsets.UTF_8) : "";
            StringBuilder b = new StringBuilder(old);
            if (!old.isEmpty() && !old.endsWith("\n")) {
                b.append('\n');
            }
            String when = Instant.now().toString();
            for (BigInteger s : serials) {
                b.append(s.toString(16)).append("    # ").append(host).append(", revoked ").append(when).append('\n');
            }
            writeAtomically(deniedSerials(), b.toString());
            try (var hosts = Files.list(dir)) {
                for (Path h : hosts.filter(p -> Files.isRegularFile(p.resolve(KEY_STORE))).toList()) {
                    writeAtomically(h.resolve(DENIED_SERIALS), b.toString());
                }
            }
        } catch (IOException e) {
            throw new CertificatesException("writing the deny list " + deniedSerials() + " failed: " + e, e);
        }
        return serials;
    }

    /** Prints every certificate issued: serial, host, end of validity, and whether it is denied or expired. */
    public void list(PrintStream out) throws CertificatesException {
        Set<BigInteger> denied;
        try {
            denied = Files.exists(deniedSerials())
                    ? DeniedSerials.read(deniedSerials(), deniedSerials().toString(), null).serials() : Set.of();
        } catch (TlsSetupException e) {
            throw new CertificatesException(e.getMessage(), e);
        }
        out.println("serial\thost\tvalid until\tstate");
        Instant now = Instant.now();
        for (String[] row : issued()) {
            String state = denied.contains(new BigInteger(row[0], 16)) ? "denied"
                    : Instant.parse(row[2]).isBefore(now) ? "expired" : "valid";
            out.println(row[0] + "\t" + row[1] + "\t" + row[2] + "\t" + state);
        }
    }

    private List<String[]> issued() throws CertificatesException {
        Path f = dir.resolve(CA).resolve(ISSUED);
        if (!Files.exists(f)) {
            return List.of();
        }
        try {
            List<String[]> out = new ArrayList<>();
            List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);
            for (int i = 0; i < lines.size(); i++) {
                String[] row = lines.get(i).split("\t");
                if (row.length < 3 || !row[0].matches("[0-9a-f]+")) {
                    throw new CertificatesException(f + " line " + (i + 1) + ": not 'serial<TAB>host<TAB>valid until'");
                }
                out.add(row);
            }
            return out;
        } catch (IOException e) {
            throw new CertificatesException("cannot read " + f + ": " + e, e);
        }
    }

    private static void checkDays(int days) throws CertificatesException {
        if (days < 1 || days > 36500) {
            throw new CertificatesException("--days " + days + ": between 1 and 36500");
        }
    }

    private static void checkHostName(String host) throws CertificatesException {
        if (!host.matches("[A-Za-z0-9][A-Za-z0-9_-]{0,62}") || host.equals(CA)) {
            throw new CertificatesException("host name '" + host + "': letters, digits, - and _ (at most 63), not '" + CA + "'");
        }
    }

    /** {@code ip:<address>} for an IP literal, {@code dns:<name>} for a DNS name. */
    static String sanEntry(String name) throws CertificatesException {
        if (name.matches("\\d{1,3}(\\.\\d{1,3}){3}") || name.contains(":")) {
            try {
                String literal = name.startsWith("[") && name.endsWith("]") ? name.substring(1, name.length() - 1) : name;
                if (!literal.matches("[0-9A-Fa-f:.]+")) {
                    throw new CertificatesException("'" + name + "' is not an IP address");
                }
                return "ip:" + InetAddress.getByName(literal).getHostAddress();
            } catch (java.net.UnknownHostException e) {
                throw new CertificatesException("'" + name + "' is not an IP address");
            }
        }
        if (!name.matches("(?i)[a-z0-9]([a-z0-9-]{0,61}[a-z0-9])?(\\.[a-z0-9]([a-z0-9-]{0,61}[a-z0-9])?)*")) {
            throw new CertificatesException("'" + name + "' is neither an IP address nor a DNS name");
        }
        return "dns:" + name;
    }

    private Path staging(String name) throws CertificatesException {
        try {
            makeFolders(dir);
            Path s = Files.createTempDirectory(dir, "." + name + ".staging-");
            setMode(s, "rwx------");
            return s;
        } catch (IOException e) {
            throw new CertificatesException("cannot make a folder in " + dir + ": " + e, e);
        }
    }

    /** Renames {@code staging} to {@code target}, first moving an existing target aside (replace = true). */
    private static void swapIn(Path staging, Path target, boolean replace) throws IOException, CertificatesException {
        if (Files.exists(target)) {
            if (!replace) {
                throw new CertificatesException(target + " exists");
            }
            Path aside = target.resolveSibling(target.getFileName() + ".replaced-" + STAMP.format(Instant.now()));
            AtomicFile.move(target, aside);
        }
        try {
            AtomicFile.move(staging, target);
        } catch (IOException e) {
            if (Files.exists(target)) {
                throw new CertificatesException(target + " appeared meanwhile (another run?)", e);
            }
            throw e;
        }
    }

    private static void deleteStaging(Path staging) {
        try (var walk = Files.walk(staging)) {
            for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        } catch (IOException e) {
            // a staging folder left behind holds nothing anyone relies on; its name says what it is
        }
    }

    private void keytool(Map<String, String> env, String... args) throws CertificatesException {
        List<String> cmd = new ArrayList<>();
        cmd.add(keytool.toString());
        cmd.add("-J-Duser.language=en");
        // a short-lived tool: the quick JIT tier and the serial collector halve its start-up
        cmd.add("-J-XX:TieredStopAtLevel=1");
        cmd.add("-J-XX:+UseSerialGC");
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true);
        pb.environment().putAll(env);
        try {
            Process p = pb.start();
            p.getOutputStream().close();
            byte[] output;
            try (InputStream in = p.getInputStream()) {
                output = in.readAllBytes();
            }
            if (!p.waitFor(120, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new CertificatesException("keytool " + args[0] + " did not end within 120 s");
            }
            if (p.exitValue() != 0) {
                throw new CertificatesException("keytool " + String.join(" ", args) + " failed (status " + p.exitValue()
                        + "): " + new String(output, StandardCharsets.UTF_8).strip());
            }
        } catch (IOException e) {
            throw new CertificatesException("cannot run " + keytool + ": " + e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new CertificatesException("interrupted while keytool ran");
        }
    }

    private static X509Certificate readCertificate(Path pem) throws CertificatesException {
        try {
            byte[] bytes = Files.readAllBytes(pem);
            return (X509Certificate) CertificateFactory.getInstance("X.509").generateCertificate(new ByteArrayInputStream(bytes));
        } catch (IOException | CertificateException e) {
            throw new CertificatesException("cannot read the certificate " + pem + ": " + e, e);
        }
    }

    private static char[] newPassword() {
        byte[] b = new byte[18];
        new SecureRandom().nextBytes(b);
        return Base64.getUrlEncoder().withoutPadding().encodeToString(b).toCharArray();
    }

    private static void writePrivate(Path file, String text) throws IOException {
        Files.createFile(file);
        setMode(file, "rw-------");
        Files.writeString(file, text, StandardCharsets.UTF_8);
    }

    private static void makePrivate(Path file) throws IOException {
        setMode(file, "rw-------");
    }

    /**
     * Creates {@code folder} and its missing parents, each {@code rwx------} whatever the umask,
     * and takes group and others' write permission from {@code folder} where it existed: whoever
     * can write the folder could swap a host's stores.
     */
    private static void makeFolders(Path folder) throws IOException {
        Path abs = folder.toAbsolutePath().normalize();
        java.util.ArrayDeque<Path> missing = new java.util.ArrayDeque<>();
        for (Path p = abs; p != null && !Files.exists(p); p = p.getParent()) {
            missing.push(p);
        }
        for (Path p : missing) {
            Files.createDirectory(p);
            setMode(p, "rwx------");
        }
        if (Files.getFileAttributeView(abs, PosixFileAttributeView.class) != null) {
            var perms = new java.util.HashSet<>(Files.getPosixFilePermissions(abs));
            if (perms.remove(java.nio.file.attribute.PosixFilePermission.GROUP_WRITE)
                    | perms.remove(java.nio.file.attribute.PosixFilePermission.OTHERS_WRITE)) {
                Files.setPosixFilePermissions(abs, perms);
            }
        }
    }

    private static void setMode(Path p, String mode) throws IOException {
        if (Files.getFileAttributeView(p, PosixFileAttributeView.class) != null) {
            Files.setPosixFilePermissions(p, PosixFilePermissions.fromString(mode));
        }
    }

    /** Writes {@code file} whole or not at all (temporary file beside, then rename). */
    private static void writeAtomically(Path file, String text) throws IOException {
        AtomicFile.writeString(file, text, "rw-r--r--");
    }

    /** The host folders present now (replaced ones left out), by host name. */
    public Map<String, Path> hostFolders() throws CertificatesException {
        Map<String, Path> out = new LinkedHashMap<>();
        try (var list = Files.list(dir)) {
            for (Path h : list.sorted().toList()) {
                if (Files.isRegularFile(h.resolve(KEY_STORE)) && !h.getFileName().toString().contains(".")) {
                    out.put(h.getFileName().toString(), h);
                }
            }
        } catch (IOException e) {
            throw new CertificatesException("cannot list " + dir + ": " + e, e);
        }
        return out;
    }
}
